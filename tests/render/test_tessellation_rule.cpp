// The level-of-detail rule of the tessellated terrain on its CPU mirror (render/tessellation_lod.cpp;
// tests/render/test_lod.cpp holds the GLSL to it).
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include "relief/core/hash.hpp"
#include "relief/render/camera.hpp"
#include "relief/render/tessellation_lod.hpp"

using namespace relief::render;

namespace {
glm::vec3 random_point(std::uint32_t i) {
  auto unit = [&](std::uint32_t k) { return relief::hash_to_unit_float(relief::hash_u32(i * 7u + k)); };
  return {unit(1) * 4000.0f - 2000.0f, unit(2) * 600.0f, unit(3) * 4000.0f - 2000.0f};
}

// The rule of a 1280 x 720 view from `camera`.
TessellationRule rule_for(const Camera& camera, float target_edge_px) {
  TessellationRule rule;
  rule.viewport_px = {1280.0f, 720.0f};
  rule.pixels_per_radian = 720.0f / (2.0f * std::tan(glm::radians(camera.fov_deg) * 0.5f));
  rule.target_edge_px = target_edge_px;
  rule.max_level = 64.0f;
  rule.view_projection = camera.projection(1280.0f / 720.0f) * camera.view();
  return rule;
}

Camera looking_north() {
  Camera camera;
  camera.position = {0.0f, 100.0f, 0.0f};
  camera.yaw_deg = 0.0f;
  camera.pitch_deg = 0.0f;
  camera.far_plane = 200000.0f;
  return camera;
}
}  // namespace

// The two patches on either side of an edge see its endpoints in opposite orders; the level must not
// care, bit for bit, or the edge gets different vertices on each side and cracks.
TEST(TessellationRule, EdgeLevelIsSymmetricSoSharedEdgesMatch) {
  Camera camera = looking_north();
  camera.pitch_deg = 30.0f;
  const TessellationRule rule = rule_for(camera, 6.0f);
  for (std::uint32_t i = 0; i < 5000; ++i) {
    const glm::vec3 a = random_point(i), b = random_point(i + 100000), eye = random_point(i + 200000);
    ASSERT_EQ(tessellation_edge_level(a, b, eye, rule), tessellation_edge_level(b, a, eye, rule)) << i;
  }
}

TEST(TessellationRule, LevelFollowsProjectedSize) {
  const TessellationRule rule = rule_for(looking_north(), 8.0f);
  const glm::vec3 eye(0.0f, 100.0f, 0.0f);
  // An edge of 64 m across the view 1 km ahead: 64 / 1000 rad * ppr px/rad over 8 px per edge.
  const float level = 64.0f / 1000.0f * rule.pixels_per_radian / 8.0f;
  EXPECT_NEAR(tessellation_edge_level({-32, 100, -1000}, {32, 100, -1000}, eye, rule), level, 1e-3f);
  // Twice as far, half the level; far away the minimum 1; up close the maximum.
  EXPECT_NEAR(tessellation_edge_level({-32, 100, -2000}, {32, 100, -2000}, eye, rule), level / 2.0f, 1e-3f);
  EXPECT_EQ(tessellation_edge_level({-32, 100, -100000}, {32, 100, -100000}, eye, rule), 1.0f);
  EXPECT_EQ(tessellation_edge_level({-32, 100, -10}, {32, 100, -10}, eye, rule), 64.0f);
  // An edge around the eye does not divide by zero.
  EXPECT_EQ(tessellation_edge_level({-32, 100, 0}, {32, 100, 0}, eye, rule), 64.0f);
  // A smaller target means more detail.
  const TessellationRule fine = rule_for(looking_north(), 2.0f);
  EXPECT_NEAR(tessellation_edge_level({-32, 100, -1000}, {32, 100, -1000}, eye, fine), level * 4.0f, 4e-3f);
}

// The same 64 m edge 1 km ahead, seen end on (pointing at the eye): its projected length is nearly
// nothing, so it gets the floor, a quarter of its level as a sphere; seen from a grazing height of 2 m
// a 64 m edge of ground running away from the eye gets far fewer vertices than across the view.
TEST(TessellationRule, AnEdgeSeenEndOnGetsAQuarterOfItsSphereLevel) {
  const TessellationRule rule = rule_for(looking_north(), 1.0f);
  const glm::vec3 eye(0.0f, 100.0f, 0.0f);
  const float across = tessellation_edge_level({-32, 100, -1000}, {32, 100, -1000}, eye, rule);
  const float end_on = tessellation_edge_level({0, 100, -968}, {0, 100, -1032}, eye, rule);
  EXPECT_NEAR(end_on, tessellation_sphere_floor * across, 1e-3f * across);
  Camera low = looking_north();
  low.position.y = 2.0f;
  const TessellationRule grazing = rule_for(low, 8.0f);
  const glm::vec3 low_eye(0.0f, 2.0f, 0.0f);
  const float ground_across = tessellation_edge_level({-32, 0, -300}, {32, 0, -300}, low_eye, grazing);
  const float ground_along = tessellation_edge_level({0, 0, -268}, {0, 0, -332}, low_eye, grazing);
  EXPECT_LT(ground_along, 0.3f * ground_across);
}

TEST(TessellationRule, FrustumKeepsWhatIsInFrontAndDropsWhatIsBehind) {
  Camera camera;
  camera.position = {0.0f, 100.0f, 0.0f};
  camera.yaw_deg = 0.0f;  // looking north, -z
  camera.pitch_deg = 0.0f;
  const auto planes = frustum_planes(camera.projection(16.0f / 9.0f) * camera.view());
  EXPECT_TRUE(box_visible({-10, 90, -510}, {10, 110, -490}, planes));       // straight ahead
  EXPECT_FALSE(box_visible({-10, 90, 490}, {10, 110, 510}, planes));        // behind
  EXPECT_FALSE(box_visible({5000, 90, -510}, {5020, 110, -490}, planes));   // far to the right
  EXPECT_FALSE(box_visible({-10, 90, -30000}, {10, 110, -29990}, planes));  // beyond the far plane
  // A box that straddles the view's edge is kept.
  EXPECT_TRUE(box_visible({-2000, 90, -600}, {-100, 110, -500}, planes));
  // A point inside the frustum is on the inner side of every plane.
  const glm::vec3 inside(0.0f, 100.0f, -300.0f);
  for (const glm::vec4& p : planes) EXPECT_GT(glm::dot(glm::vec3(p), inside) + p.w, 0.0f);
}

// A draw's patches tessellate into at most 65536 vertices, Mesa's 16-bit limit, at every level limit,
// and the draws cover the patches once, in order.
TEST(TessellationRule, PatchDrawsStayWithinSixteenBitVertexNumbers) {
  EXPECT_EQ(patches_per_draw(64), 15);  // 15 x 65^2 = 63375
  for (int max_level = 1; max_level <= 64; ++max_level) {
    const int even = max_level + (max_level & 1);  // fractional_even_spacing rounds up to even
    EXPECT_LE(patches_per_draw(max_level) * (even + 1) * (even + 1), 65536) << max_level;
  }
  for (int patches : {1, 15, 16, 36, 1024}) {
    const PatchDraws draws = patch_draws(patches, 4, 64);
    ASSERT_EQ(draws.first.size(), draws.count.size());
    int next = 0;
    for (std::size_t i = 0; i < draws.first.size(); ++i) {
      EXPECT_EQ(draws.first[i], next);
      EXPECT_GT(draws.count[i], 0);
      EXPECT_LE(draws.count[i], 4 * 15);
      next += draws.count[i];
    }
    EXPECT_EQ(next, 4 * patches);
  }
}
