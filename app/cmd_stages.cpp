// relief stages: what the terrain pipeline can run, read from the stages' own parameter descriptions
// (the same ones the preset reader, validation and the viewer use).
#include <cstdio>
#include <memory>
#include <string>

#include "commands.hpp"
#include "relief/core/error.hpp"
#include "relief/core/parameter.hpp"
#include "relief/terrain/stage.hpp"

namespace relief::app {

namespace {
std::string type_name(ParameterType type) {
  switch (type) {
    case ParameterType::integer:
      return "integer";
    case ParameterType::boolean:
      return "boolean";
    case ParameterType::real:
      break;
  }
  return "number";
}

std::string default_text(const ParameterSpec& spec) {
  if (spec.type == ParameterType::boolean) return spec.default_value != 0.0 ? "true" : "false";
  return format_shortest(spec.default_value);
}

int run_stages_command(bool markdown) {
  for (const terrain::StageKind* kind : terrain::stage_kinds()) {
    std::string masks;
    for (std::string_view mask : kind->masks) masks += (masks.empty() ? "" : ", ") + std::string(mask);
    if (markdown) {
      std::printf(
          "### `%s`\n\n%s Masks: %s.\n\n| key | type | range | default | what it does "
          "|\n|---|---|---|---|---|\n",
          std::string(kind->name).c_str(), std::string(kind->help).c_str(), masks.c_str());
      for (const ParameterSpec& spec : kind->parameters)
        std::printf("| `%s` | %s | %s | %s | %s |\n", std::string(spec.key).c_str(),
                    type_name(spec.type).c_str(), describe_range(spec).c_str(), default_text(spec).c_str(),
                    std::string(spec.help).c_str());
      std::printf("\n");
    } else {
      std::printf("%s: %s\n  masks: %s\n", std::string(kind->name).c_str(), std::string(kind->help).c_str(),
                  masks.c_str());
      for (const ParameterSpec& spec : kind->parameters)
        std::printf("  %-24s %-8s %-28s default %-10s %s\n", std::string(spec.key).c_str(),
                    type_name(spec.type).c_str(), describe_range(spec).c_str(), default_text(spec).c_str(),
                    std::string(spec.help).c_str());
    }
  }
  return 0;
}
}  // namespace

void add_stages_command(CLI::App& app, Runner& run) {
  auto markdown = std::make_shared<bool>(false);
  CLI::App* command = app.add_subcommand(
      "stages", "List the terrain pipeline's stages (a preset's \"stages\") and their parameters");
  command->add_flag("--markdown", *markdown, "As Markdown tables (docs/manual.md is made from this)");
  command->callback([&run, markdown] { run = [markdown] { return run_stages_command(*markdown); }; });
}

}  // namespace relief::app
