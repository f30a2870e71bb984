// L-system derivation against textbook results ("The Algorithmic Beauty of Plants", ABOP).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "relief/core/error.hpp"
#include "relief/vegetation/expression.hpp"
#include "relief/vegetation/lsystem.hpp"

namespace relief::vegetation {
namespace {

std::string derived(const std::string& grammar, int iterations, std::uint32_t seed = 1) {
  return to_string(derive(parse_lsystem(grammar, "test"), iterations, seed));
}

std::string error_of(const std::string& grammar) {
  try {
    parse_lsystem(grammar, "test");
  } catch (const Error& error) {
    return error.what();
  }
  return "";
}

// Lindenmayer's algae (ABOP 1.1): A -> AB, B -> A; the lengths are the Fibonacci numbers.
TEST(LSystem, AlgaeLengthsAreFibonacciNumbers) {
  const LSystem algae = parse_lsystem("axiom: A\nrule: A -> AB\nrule: B -> A\n", "algae");
  EXPECT_EQ(to_string(derive(algae, 5, 1)), "ABAABABAABAAB");
  std::size_t a = 1, b = 1;  // F(1), F(2)
  for (int n = 0; n <= 25; ++n) {
    EXPECT_EQ(derive(algae, n, 1).size(), b) << "n = " << n;
    const std::size_t next = a + b;
    a = b;
    b = next;
  }
}

// A bracketed edge-rewriting system (ABOP fig. 1.24 a): the strings of the first two steps.
TEST(LSystem, BracketedSystemGivesTheKnownStrings) {
  const std::string grammar = "angle: 25.7\naxiom: F\nrule: F -> F[+F]F[-F]F\n";
  EXPECT_EQ(derived(grammar, 1), "F[+F]F[-F]F");
  EXPECT_EQ(derived(grammar, 2), "F[+F]F[-F]F[+F[+F]F[-F]F]F[+F]F[-F]F[-F[+F]F[-F]F]F[+F]F[-F]F");
}

// Parametric: the derivation of ABOP fig. 1.31 (conditions on the parameters), step by step.
TEST(LSystem, ParametricConditionsAreEvaluatedRight) {
  const std::string grammar =
      "axiom: B(2)A(4,4)\n"
      "rule: A(x,y) if y <= 3 -> A(x*2, x+y)\n"
      "rule: A(x,y) if y > 3 -> B(x)A(x/y, 0)\n"
      "rule: B(x) if x < 1 -> C\n"
      "rule: B(x) if x >= 1 -> B(x-1)\n";
  EXPECT_EQ(derived(grammar, 1), "B(1)B(4)A(1,0)");
  EXPECT_EQ(derived(grammar, 2), "B(0)B(3)A(2,1)");
  EXPECT_EQ(derived(grammar, 3), "CB(2)A(4,3)");
  EXPECT_EQ(derived(grammar, 4), "CB(1)A(8,7)");
  EXPECT_EQ(derived(grammar, 5), "CB(0)B(8)A(1.14286,0)");
}

// Context-sensitive: a signal b travels right along a filament, one cell a step, across a branch it
// skips (ABOP 1.8: the right context of a module skips the branches that start after it).
TEST(LSystem, LeftContextPropagatesASignal) {
  const std::string grammar = "axiom: baaaa\nrule: b < a -> b\nrule: b -> a\n";
  EXPECT_EQ(derived(grammar, 1), "abaaa");
  EXPECT_EQ(derived(grammar, 3), "aaaba");
  // Through a branch: the module after ']' has, as its left context, the module before '['.
  EXPECT_EQ(derived("axiom: ba[aa]a\nrule: b < a -> b\nrule: b -> a\n", 2), "aa[ba]b");
  // Ignored letters are skipped: + between b and a does not block the signal.
  EXPECT_EQ(derived("ignore: +\naxiom: b+a\nrule: b < a -> b\nrule: b -> a\n", 1), "a+b");
  // Right context, with parameters bound from it.
  EXPECT_EQ(derived("axiom: A(1)B(5)\nrule: A(x) > B(y) -> A(x+y)\n", 1), "A(6)B(5)");
}

TEST(LSystem, StochasticChoicesAreReproducibleAndFollowTheirWeights) {
  const std::string grammar =
      "axiom: " + std::string(20000, 'A') + "\nrule: A -> B with 1\nrule: A -> C with 3\nrule: C -> D\n";
  const LSystem system = parse_lsystem(grammar, "test");
  const std::vector<Module> one = derive(system, 1, 7), again = derive(system, 1, 7),
                            other = derive(system, 1, 8);
  EXPECT_EQ(one, again) << "the same seed must give the same string";
  EXPECT_NE(one, other) << "another seed should give another string";
  int b = 0;
  for (const Module& m : one) b += m.symbol == 'B';
  // Weight 1 of 4: 5000 expected, binomial deviation 61; 4 deviations either way.
  EXPECT_NEAR(b, 5000, 245);
  // A deterministic rule still applies next to stochastic ones: every C became D.
  const std::vector<Module> two = derive(system, 2, 7);
  for (std::size_t i = 0; i < two.size(); ++i) EXPECT_EQ(two[i].symbol == 'D', one[i].symbol == 'C');
}

TEST(LSystem, DefinesAndExpressions) {
  EXPECT_EQ(derived("define: r = 0.5\ndefine: s = r * 4\naxiom: A(1)\nrule: A(x) -> A(x * r + s)\n", 2),
            "A(3.25)");
  const std::vector<std::string> names = {"x", "y"};
  const std::vector<double> values = {3.0, 4.0};
  EXPECT_EQ(Expression::parse("x + y * 2", names).evaluate(values), 11.0);
  EXPECT_EQ(Expression::parse("(x + y) * 2", names).evaluate(values), 14.0);
  EXPECT_EQ(Expression::parse("2 ^ 3 ^ 2", names).evaluate(values), 512.0);  // right-associative
  EXPECT_EQ(Expression::parse("-x ^ 2", names).evaluate(values), -9.0);
  EXPECT_EQ(Expression::parse("sqrt(x*x + y*y)", names).evaluate(values), 5.0);
  EXPECT_EQ(Expression::parse("x < y && !(x >= y) || 0", names).evaluate(values), 1.0);
  EXPECT_EQ(Expression::parse("x != 3", names).evaluate(values), 0.0);
  EXPECT_NEAR(
      Expression::parse("sin(30) + cos(60) + max(x, y) - min(x, y) + abs(-2)", names).evaluate(values), 4.0,
      1e-12);
}

TEST(LSystem, BadGrammarsAreRefusedWithTheLine) {
  EXPECT_NE(error_of("axiom: A\nrule: A B\n").find("line 2"), std::string::npos);
  EXPECT_NE(error_of("axiom: A\nrule: A B\n").find("no '->'"), std::string::npos);
  EXPECT_NE(error_of("axiom: A\ncolour: red\n").find("unknown key 'colour'"), std::string::npos);
  EXPECT_NE(error_of("rule: A -> B\n").find("no axiom"), std::string::npos);
  EXPECT_NE(error_of("axiom: A(1)\nrule: A(x) -> A(y)\n").find("unknown name 'y'"), std::string::npos);
  EXPECT_NE(error_of("axiom: A(1\n").find("unbalanced"), std::string::npos);
  EXPECT_NE(error_of("axiom: A\nangle: 400\n").find("angle 400 is outside [-360, 360]"), std::string::npos);
  EXPECT_NE(error_of("axiom: A\niterations: 2.5\n").find("not a whole number"), std::string::npos);
  EXPECT_NE(error_of("axiom: A\nrule: A(x, x) -> A\n").find("bound twice"), std::string::npos);
  EXPECT_NE(error_of("axiom: A\nrule: A -> B with -1\n").find("outside"), std::string::npos);
  EXPECT_NE(error_of("axiom: A(1 +* 2)\n").find("expression '1 +* 2'"), std::string::npos);
}

TEST(LSystem, DerivationStopsBeforeMemoryRunsOut) {
  const LSystem doubling = parse_lsystem("name: doubling\naxiom: A\nrule: A -> AA\n", "test");
  try {
    derive(doubling, 30, 1, 1000);
    FAIL() << "no error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("passes 1000 modules at iteration 10"), std::string::npos)
        << error.what();
  }
  EXPECT_THROW(derive(doubling, 65, 1), Error);
}

}  // namespace
}  // namespace relief::vegetation
