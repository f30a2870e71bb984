#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "relief/gl/program_variants.hpp"
#include "relief/gl/shader.hpp"
#include "relief/terrain/stage.hpp"
#include "relief/terrain/stream_power.hpp"

namespace relief::render {

// The stream-power stage (terrain/stream_power.cpp) as compute passes (stream_power_*.comp.glsl), in
// double like the reference: its depression fill raises flats by 1e-9 of the height, which a float
// cannot hold, and the receivers on those flats decide where whole rivers go. Each step:
//  - the depression fill, skipped as in the reference when every cell has a lower neighbour: Planchon &
//    Darboux's fixed point, unique, so any schedule of updates reaches it; passes over 8 x 8 tiles (one
//    invocation sweeping each) that the previous pass queued, starting from the previous step's
//    network, until no tile changes;
//  - D8 receivers on the filled surface, with the reference's slopes and tie order;
//  - the outlet-first order, one level (receiver steps to an outlet) per pass;
//  - drainage area as integer cell counts, added to the receivers level by level from the deepest;
//  - the implicit solve level by level from the outlets (closed form for n = 1, Newton otherwise),
//    each cell once its receiver is final, with the reference's double operations;
//  - the diffusion sub-steps.
// No pass depends on the order cells run in (gathers, integer atomics, Jacobi between tiles), so reruns
// are bit-identical. The fill's fixed point is the one the reference's priority flood reaches (it takes
// every cell, raised ones too, in order of its filled height), so the two agree on exact flats as well.
// The multi-scale schedule is the reference's own (terrain::run_stream_power), around these passes.
class StreamPowerGpu {
 public:
  explicit StreamPowerGpu(const gl::ShaderLibrary& library);
  ~StreamPowerGpu();
  StreamPowerGpu(const StreamPowerGpu&) = delete;
  StreamPowerGpu& operator=(const StreamPowerGpu&) = delete;

  // The stage: the same parameters, masks, progress and cancelling as its reference. Throws
  // relief::Error as the reference does for maps it cannot work on.
  void run(terrain::TerrainMaps& maps, const ParameterValues& values, const terrain::StageProgress& progress);

  // The network one step sees on `heights` (width x height, row-major): for checking the passes against
  // fill_depressions and drainage_network.
  struct Network {
    std::vector<double> filled;
    std::vector<std::int32_t> receiver;     // cell index, itself for an outlet
    std::vector<std::uint32_t> area_cells;  // drainage area in cells
    int levels = 0;                         // of the outlet-first order: 1 + the longest receiver chain
    int fill_passes = 0;
  };
  // Cells at or below sea_level are outlets, as the stage's sea.
  Network network(const std::vector<double>& heights, int width, int height, double spacing_x,
                  double spacing_z, double sea_level = -std::numeric_limits<double>::infinity());

  // Where the processor time of the runs since the last reset went (milliseconds, the whole process:
  // llvmpipe's threads too; levels includes the receivers). Only counted when enabled: each phase then
  // ends with glFinish, which the plain run avoids.
  struct Timings {
    double fill = 0, levels = 0, area = 0, erode = 0, diffuse = 0;
    long steps = 0, fill_passes = 0, level_passes = 0, diffusion_passes = 0, visits = 0;  // visits: tiles
  };
  void enable_timings(bool on) { timing_ = on; }
  const Timings& timings() const { return timings_; }
  void reset_timings() { timings_ = {}; }

 private:
  struct Buffers;
  struct StepSettings;
  std::vector<const gl::Program*> all_programs();
  Buffers& buffers_for(int width, int height);
  void set_sea_level(double sea_level);
  // The solver of one level for terrain::run_stream_power: the reference's steps as compute passes.
  std::vector<double> erode_level(std::vector<double>& h, const terrain::StreamPowerLevel& level,
                                  const terrain::StreamPowerSettings& settings,
                                  const std::function<bool()>& step_done);
  void upload_heights(Buffers& b, const std::vector<double>& heights);
  void set_distances(double spacing_x, double spacing_z);
  // From +infinity, or from the previous step's network when it has `previous_levels` levels.
  int fill(Buffers& b, int previous_levels);
  int order_levels(Buffers& b, bool deposit);
  void accumulate_area(Buffers& b, int levels);
  void erode(Buffers& b, int levels, const StepSettings& s);
  void diffuse(Buffers& b, const StepSettings& s);
  void phase_done(double& total);

  gl::ReloadableProgram fill_init_;
  gl::ReloadableProgram fill_warm_;
  gl::ReloadableProgram fill_check_;
  gl::ReloadableProgram drains_;
  gl::ReloadableProgram fill_pass_;
  gl::ProgramVariants receivers_;
  gl::ReloadableProgram levels_;
  gl::ReloadableProgram area_;
  gl::ProgramVariants erode_;
  gl::ReloadableProgram diffuse_;
  std::unique_ptr<Buffers> buffers_;
  std::uint32_t pass_ = 0;  // fill passes in this run: the tiles' queue stamps
  bool timing_ = false;
  Timings timings_;
  double phase_start_ = 0.0;
};

}  // namespace relief::render
