#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "relief/gl/context.hpp"
#include "relief/gl/shader.hpp"

// One headless OpenGL 4.5 context for every test in the binary. A machine without one fails the tests
// (it never skips them): the GL paths are part of what we ship.
class GlTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!context_) context_ = std::make_unique<relief::gl::HeadlessContext>();
  }
  static relief::gl::HeadlessContext& context() { return *context_; }
  static const relief::gl::ShaderLibrary& shaders() {
    static relief::gl::ShaderLibrary library;
    return library;
  }

 private:
  static inline std::unique_ptr<relief::gl::HeadlessContext> context_;
};
