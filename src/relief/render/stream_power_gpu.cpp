#include "relief/render/stream_power_gpu.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <string>
#include <utility>

#include "relief/core/error.hpp"
#include "relief/gl/debug.hpp"
#include "relief/gl/objects.hpp"

namespace relief::render {

namespace {
// terrain/drainage_network.cpp's neighbour order (stream_power_common.glsl has the same table).
constexpr int neighbour_dx[8] = {1, -1, 0, 0, 1, -1, 1, -1};
constexpr int neighbour_dz[8] = {0, 0, 1, -1, 1, 1, -1, -1};
constexpr std::uint32_t outlet = 8;

// The shaders' CellList: a list of cells and the indirect dispatch over it.
struct CellList {
  std::uint32_t first = 0, count = 0, groups = 0, one_y = 1, one_z = 1, unused[3] = {0, 0, 0};
};
static_assert(sizeof(CellList) == 32);
constexpr std::size_t dispatch_offset = 8;  // of groups, one_y, one_z within a CellList
constexpr std::size_t closed_offset = 4;    // of the flag: some cell has no lower neighbour
constexpr std::size_t visits_offset = 32;   // of the visit lists in the control buffer
// Fill passes (and levels) issued between two looks at whether the work is done: each look waits for
// the GPU, each pass issued after the end costs an empty dispatch.
constexpr int fill_batch = 16;
constexpr int level_batch = 32;
constexpr auto level_batch_size = static_cast<std::size_t>(level_batch);

enum Binding : GLuint {
  heights_binding = 0,
  fill_a_binding = 1,
  fill_b_binding = 2,
  rate_binding = 3,
  receiver_binding = 5,
  area_binding = 6,
  order_binding = 7,
  levels_binding = 8,
  visit_binding = 9,
  visit_next_binding = 10,
  queued_binding = 11,
  control_binding = 12,
  area_power_binding = 13,
  next_heights_binding = 14,
  donors_binding = 19,
};

void bind(GLuint binding, const gl::Buffer& buffer) {
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, binding, buffer.id());
}

void clear(const gl::Buffer& buffer, std::size_t offset, std::size_t bytes) {
  glClearNamedBufferSubData(buffer.id(), GL_R32UI, static_cast<GLintptr>(offset),
                            static_cast<GLsizeiptr>(bytes), GL_RED_INTEGER, GL_UNSIGNED_INT, nullptr);
}

void after_pass() {
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
}

// Processor time of the whole process (llvmpipe's threads included), milliseconds: on a shared machine
// wall-clock time mostly measures the neighbours.
double process_ms() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e3 +
         static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-3;
}
}  // namespace

struct StreamPowerGpu::Buffers {
  int width, height;
  std::size_t cells;
  // Levels `levels` has room for. A chain can hold every inner cell, one level each, but rivers reach an
  // outlet in a few times the map's side: the buffer grows when a step needs more.
  std::size_t level_capacity;
  int tiles_x, tiles_y;  // the fill's 8 x 8 tiles
  std::size_t tiles;
  gl::Buffer heights, next_heights, fill_a, fill_b, rate, receiver, area, order, levels, visit_a, visit_b,
      queued, control, area_power, every_tile, donors;
  std::size_t levels_written = 0;  // entries of `levels` the last step wrote: cleared before the next

  Buffers(int w, int h)
      : width(w),
        height(h),
        cells(static_cast<std::size_t>(w) * static_cast<std::size_t>(h)),
        level_capacity(std::min(cells + 2, 4 * static_cast<std::size_t>(w + h) + level_batch_size + 2)),
        tiles_x((w + 7) / 8),
        tiles_y((h + 7) / 8),
        tiles(static_cast<std::size_t>(tiles_x) * static_cast<std::size_t>(tiles_y)),
        heights(gl::Buffer::dynamic(cells * sizeof(double))),
        next_heights(cells * sizeof(double), nullptr),
        fill_a(cells * sizeof(double), nullptr),
        fill_b(cells * sizeof(double), nullptr),
        rate(gl::Buffer::dynamic(cells * sizeof(double))),
        receiver(cells * sizeof(std::uint32_t), nullptr),
        area(cells * sizeof(std::uint32_t), nullptr),
        order(cells * sizeof(std::uint32_t), nullptr),
        levels(level_capacity * sizeof(CellList), nullptr),
        visit_a(cells * sizeof(std::uint32_t), nullptr),
        visit_b(cells * sizeof(std::uint32_t), nullptr),
        queued(cells * sizeof(std::uint32_t), nullptr),
        control(gl::Buffer::dynamic(visits_offset + (fill_batch + 1) * sizeof(CellList))),
        area_power(gl::Buffer::dynamic((cells + 1) * sizeof(double))),
        every_tile(gl::Buffer::dynamic(tiles * sizeof(std::uint32_t))),
        donors(cells * sizeof(std::uint32_t), nullptr) {
    clear(levels, 0, levels.size());
    std::vector<std::uint32_t> all(tiles);
    for (std::size_t t = 0; t < tiles; ++t) all[t] = static_cast<std::uint32_t>(t);
    every_tile.update(0, all.size() * sizeof(std::uint32_t), all.data());
  }
};

// What every step of one run uses, computed once on the CPU as the reference computes it.
struct StreamPowerGpu::StepSettings {
  double time_step = 0.0;
  double erodibility_time = 0.0;  // K dt
  double slope_exponent = 1.0;
  std::array<double, 8> distance_power{};
  std::array<double, 8> max_drop{};  // the slope limit times the distance to neighbour k
  bool limited = false;              // SLOPE_LIMIT
  int erode_variant = 1;             // SLOPE_EXPONENT: 1, 2, or 0 for any other n
  int substeps = 0;                  // diffusion; 0 without
  double sub_k = 0.0, dx2 = 0.0, dz2 = 0.0;
};

StreamPowerGpu::StreamPowerGpu(const gl::ShaderLibrary& library)
    : fill_init_(library, {{GL_COMPUTE_SHADER, "stream_power_fill_init.comp.glsl"}}),
      fill_warm_(library, {{GL_COMPUTE_SHADER, "stream_power_fill_warm.comp.glsl"}}),
      fill_check_(library, {{GL_COMPUTE_SHADER, "stream_power_fill_check.comp.glsl"}}),
      drains_(library, {{GL_COMPUTE_SHADER, "stream_power_drains.comp.glsl"}}),
      fill_pass_(library, {{GL_COMPUTE_SHADER, "stream_power_fill.comp.glsl"}}),
      receivers_(library, {{GL_COMPUTE_SHADER, "stream_power_receivers.comp.glsl"}}),
      levels_(library, {{GL_COMPUTE_SHADER, "stream_power_levels.comp.glsl"}}),
      area_(library, {{GL_COMPUTE_SHADER, "stream_power_area.comp.glsl"}}),
      erode_(library, {{GL_COMPUTE_SHADER, "stream_power_erode.comp.glsl"}}),
      diffuse_(library, {{GL_COMPUTE_SHADER, "stream_power_diffuse.comp.glsl"}}) {}

StreamPowerGpu::~StreamPowerGpu() = default;

std::vector<const gl::Program*> StreamPowerGpu::all_programs() {
  std::vector<const gl::Program*> programs = {&fill_init_.program(),
                                              &fill_warm_.program(),
                                              &fill_check_.program(),
                                              &drains_.program(),
                                              &fill_pass_.program(),
                                              &receivers_.get(gl::shader_defines({{"DEPOSIT", 0}})),
                                              &receivers_.get(gl::shader_defines({{"DEPOSIT", 1}})),
                                              &levels_.program(),
                                              &area_.program(),
                                              &diffuse_.program()};
  for (int exponent : {0, 1, 2})
    for (int limit : {0, 1})
      programs.push_back(
          &erode_.get(gl::shader_defines({{"SLOPE_EXPONENT", exponent}, {"SLOPE_LIMIT", limit}})));
  return programs;
}

StreamPowerGpu::Buffers& StreamPowerGpu::buffers_for(int width, int height) {
  if (!buffers_ || buffers_->width != width || buffers_->height != height) {
    buffers_.reset();
    buffers_ = std::make_unique<Buffers>(width, height);
  }
  Buffers& b = *buffers_;
  // A new run restarts the queue stamps.
  clear(b.queued, 0, b.queued.size());
  pass_ = 0;
  for (const gl::Program* program : all_programs())
    glProgramUniform2i(program->id(), program->location("u_size"), width, height);
  glProgramUniform2i(fill_pass_.program().id(), fill_pass_.program().location("u_tiles"), b.tiles_x,
                     b.tiles_y);
  return b;
}

void StreamPowerGpu::set_distances(double spacing_x, double spacing_z) {
  std::array<double, 8> distance{};
  for (int d = 0; d < 8; ++d)
    distance[static_cast<std::size_t>(d)] =
        std::hypot(neighbour_dx[d] * spacing_x, neighbour_dz[d] * spacing_z);
  for (int deposit : {0, 1}) {
    const gl::Program& program = receivers_.get(gl::shader_defines({{"DEPOSIT", deposit}}));
    glProgramUniform1dv(program.id(), program.location("u_distance"), 8, distance.data());
  }
}

void StreamPowerGpu::set_sea_level(double sea_level) {
  for (const gl::Program* program : all_programs())
    glProgramUniform1d(program->id(), program->location("u_sea_level"), sea_level);
}

void StreamPowerGpu::upload_heights(Buffers& b, const std::vector<double>& heights) {
  glMemoryBarrier(GL_ALL_BARRIER_BITS);
  b.heights.update(0, b.cells * sizeof(double), heights.data());
}

void StreamPowerGpu::phase_done(double& total) {
  if (!timing_) return;
  glFinish();
  const double t = process_ms();
  total += t - phase_start_;
  phase_start_ = t;
}

int StreamPowerGpu::fill(Buffers& b, int previous_levels) {
  glMemoryBarrier(GL_ALL_BARRIER_BITS);
  // As fill_depressions: nothing to fill when every cell drains already (most steps after the first).
  clear(b.control, closed_offset, sizeof(std::uint32_t));
  bind(heights_binding, b.heights);
  bind(control_binding, b.control);
  drains_.program().use();
  glDispatchCompute(static_cast<GLuint>((b.width + 7) / 8), static_cast<GLuint>((b.height + 7) / 8), 1);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  std::uint32_t closed = 0;
  b.control.read_bytes(closed_offset, sizeof(closed), &closed);
  if (closed == 0) {
    glCopyNamedBufferSubData(b.heights.id(), b.fill_a.id(), 0, 0,
                             static_cast<GLsizeiptr>(b.cells * sizeof(double)));
    bind(fill_a_binding, b.fill_a);
    return 0;
  }
  std::array<CellList, fill_batch + 1> fresh{};
  if (previous_levels == 0) {
    // The first pass visits every tile; tiles out of reach of an outlet change nothing and drop out.
    fresh[0].count = static_cast<std::uint32_t>(b.tiles);
    fresh[0].groups = static_cast<std::uint32_t>((b.tiles + 15) / 16);
    glCopyNamedBufferSubData(b.every_tile.id(), b.visit_a.id(), 0, 0,
                             static_cast<GLsizeiptr>(b.tiles * sizeof(std::uint32_t)));
  }
  b.control.update(visits_offset, sizeof(fresh), fresh.data());
  fresh[0] = CellList{};
  bind(heights_binding, b.heights);
  bind(fill_a_binding, b.fill_a);
  bind(fill_b_binding, b.fill_b);
  bind(queued_binding, b.queued);
  bind(control_binding, b.control);
  if (previous_levels == 0) {
    fill_init_.program().use();
    glDispatchCompute(static_cast<GLuint>((b.width + 7) / 8), static_cast<GLuint>((b.height + 7) / 8), 1);
    after_pass();
  } else {
    // From the previous step's network (its receivers, order and levels are still in their buffers).
    bind(receiver_binding, b.receiver);
    bind(order_binding, b.order);
    bind(levels_binding, b.levels);
    const gl::Program& warm = fill_warm_.program();
    warm.use();
    const GLint level_location = warm.location("u_level");
    glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, b.levels.id());
    for (int level = 0; level < previous_levels; ++level) {
      glProgramUniform1ui(warm.id(), level_location, static_cast<GLuint>(level));
      glDispatchComputeIndirect(
          static_cast<GLintptr>(static_cast<std::size_t>(level) * sizeof(CellList) + dispatch_offset));
      after_pass();
    }
    // The first pass visits only the tiles the warm start left off the fixed point.
    const gl::Program& check = fill_check_.program();
    check.use();
    bind(visit_binding, b.visit_a);
    glProgramUniform1ui(check.id(), check.location("u_pass"), pass_ + 1);
    glDispatchCompute(static_cast<GLuint>(b.tiles_x), static_cast<GLuint>(b.tiles_y), 1);
    after_pass();
  }
  const gl::Program& pass = fill_pass_.program();
  pass.use();
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, b.control.id());
  const GLint pass_location = pass.location("u_pass"), slot_location = pass.location("u_slot");
  int passes = 0;
  for (;;) {
    for (int slot = 0; slot < fill_batch; ++slot, ++passes) {
      const bool odd = passes % 2 == 1;
      bind(fill_a_binding, odd ? b.fill_b : b.fill_a);
      bind(fill_b_binding, odd ? b.fill_a : b.fill_b);
      bind(visit_binding, odd ? b.visit_b : b.visit_a);
      bind(visit_next_binding, odd ? b.visit_a : b.visit_b);
      glProgramUniform1ui(pass.id(), pass_location, ++pass_);
      glProgramUniform1ui(pass.id(), slot_location, static_cast<GLuint>(slot));
      glDispatchComputeIndirect(static_cast<GLintptr>(
          visits_offset + static_cast<std::size_t>(slot) * sizeof(CellList) + dispatch_offset));
      after_pass();
    }
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    std::array<CellList, fill_batch + 1> all{};
    b.control.read_bytes(visits_offset, sizeof(all), all.data());
    for (int q = 0; q < fill_batch; ++q) timings_.visits += all[static_cast<std::size_t>(q)].count;
    CellList last = all[fill_batch];
    if (last.count == 0) break;
    // The list the batch ended with starts the next batch, in slot 0.
    glCopyNamedBufferSubData(b.control.id(), b.control.id(),
                             static_cast<GLintptr>(visits_offset + fill_batch * sizeof(CellList)),
                             static_cast<GLintptr>(visits_offset), sizeof(CellList));
    b.control.update(visits_offset + sizeof(CellList), fill_batch * sizeof(CellList), fresh.data());
  }
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
  // Converged: the last passes changed nothing, so both buffers hold the filled surface; make fill_a the
  // binding the next passes read.
  bind(fill_a_binding, b.fill_a);
  bind(fill_b_binding, b.fill_b);
  return passes;
}

int StreamPowerGpu::order_levels(Buffers& b, bool deposit) {
  glMemoryBarrier(GL_ALL_BARRIER_BITS);
  clear(b.levels, 0, std::min(b.level_capacity, b.levels_written + 2) * sizeof(CellList));
  clear(b.control, 0, sizeof(std::uint32_t));
  clear(b.donors, 0, b.donors.size());
  bind(donors_binding, b.donors);
  bind(heights_binding, b.heights);
  bind(fill_a_binding, b.fill_a);
  bind(receiver_binding, b.receiver);
  bind(area_binding, b.area);
  bind(order_binding, b.order);
  bind(levels_binding, b.levels);
  bind(control_binding, b.control);
  const gl::Program& receivers = receivers_.get(gl::shader_defines({{"DEPOSIT", deposit ? 1 : 0}}));
  receivers.use();
  glDispatchCompute(static_cast<GLuint>((b.width + 7) / 8), static_cast<GLuint>((b.height + 7) / 8), 1);
  after_pass();
  const gl::Program& levels = levels_.program();
  levels.use();
  const GLint level_location = levels.location("u_level");
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, b.levels.id());
  std::size_t level = 0;
  std::size_t count = 0;  // levels: the first empty one
  std::vector<CellList> seen(level_batch + 1);
  while (count == 0) {
    if (level + level_batch_size + 2 > b.level_capacity && b.level_capacity < b.cells + 2) {
      const std::size_t capacity =
          std::min(b.cells + 2, std::max(2 * b.level_capacity, level + level_batch_size + 2));
      gl::Buffer grown(capacity * sizeof(CellList), nullptr);
      glMemoryBarrier(GL_ALL_BARRIER_BITS);
      glCopyNamedBufferSubData(b.levels.id(), grown.id(), 0, 0,
                               static_cast<GLsizeiptr>(b.level_capacity * sizeof(CellList)));
      clear(grown, b.level_capacity * sizeof(CellList), (capacity - b.level_capacity) * sizeof(CellList));
      b.levels = std::move(grown);
      b.level_capacity = capacity;
      bind(levels_binding, b.levels);
      glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, b.levels.id());
    }
    const std::size_t first = level;
    for (int k = 0; k < level_batch && level + 1 < b.level_capacity; ++k, ++level) {
      glProgramUniform1ui(levels.id(), level_location, static_cast<GLuint>(level));
      glDispatchComputeIndirect(static_cast<GLintptr>(level * sizeof(CellList) + dispatch_offset));
      after_pass();
    }
    glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
    const std::size_t entries = level - first + 1;
    b.levels.read_bytes(first * sizeof(CellList), entries * sizeof(CellList), seen.data());
    for (std::size_t k = 0; k < entries && count == 0; ++k)
      if (seen[k].count == 0) count = first + k;
    if (count == 0 && level + 1 >= b.level_capacity)
      throw Error("stream power (GPU): more levels than cells");
  }
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
  b.levels_written = count + 1;
  std::uint32_t no_receiver = 0;
  b.control.read_bytes(0, sizeof(no_receiver), &no_receiver);
  CellList end;
  b.levels.read_bytes(count * sizeof(CellList), sizeof(end), &end);
  if (no_receiver != 0)
    throw Error("stream power (GPU): a cell has no lower neighbour after the depression fill");
  if (end.first != b.cells)
    throw Error("stream power (GPU): " + std::to_string(b.cells - end.first) +
                " cells do not reach the border");
  return static_cast<int>(count);
}

void StreamPowerGpu::accumulate_area(Buffers& b, int levels) {
  bind(receiver_binding, b.receiver);
  bind(area_binding, b.area);
  bind(order_binding, b.order);
  bind(levels_binding, b.levels);
  const gl::Program& program = area_.program();
  program.use();
  const GLint level_location = program.location("u_level");
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, b.levels.id());
  for (int level = levels - 1; level >= 1; --level) {
    glProgramUniform1ui(program.id(), level_location, static_cast<GLuint>(level));
    glDispatchComputeIndirect(
        static_cast<GLintptr>(static_cast<std::size_t>(level) * sizeof(CellList) + dispatch_offset));
    after_pass();
  }
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
}

void StreamPowerGpu::erode(Buffers& b, int levels, const StepSettings& s) {
  bind(heights_binding, b.heights);
  bind(rate_binding, b.rate);
  bind(receiver_binding, b.receiver);
  bind(area_binding, b.area);
  bind(order_binding, b.order);
  bind(levels_binding, b.levels);
  bind(area_power_binding, b.area_power);
  const gl::Program& program = erode_.get(
      gl::shader_defines({{"SLOPE_EXPONENT", s.erode_variant}, {"SLOPE_LIMIT", s.limited ? 1 : 0}}));
  program.use();
  if (s.limited) glProgramUniform1dv(program.id(), program.location("u_max_drop"), 8, s.max_drop.data());
  glProgramUniform1d(program.id(), program.location("u_time_step"), s.time_step);
  glProgramUniform1d(program.id(), program.location("u_erodibility_time"), s.erodibility_time);
  glProgramUniform1d(program.id(), program.location("u_slope_exponent"), s.slope_exponent);
  glProgramUniform1dv(program.id(), program.location("u_distance_power"), 8, s.distance_power.data());
  const GLint level_location = program.location("u_level");
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, b.levels.id());
  for (int level = 1; level < levels; ++level) {
    glProgramUniform1ui(program.id(), level_location, static_cast<GLuint>(level));
    glDispatchComputeIndirect(
        static_cast<GLintptr>(static_cast<std::size_t>(level) * sizeof(CellList) + dispatch_offset));
    after_pass();
  }
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
}

void StreamPowerGpu::diffuse(Buffers& b, const StepSettings& s) {
  if (s.substeps == 0) return;
  const gl::Program& program = diffuse_.program();
  program.use();
  glProgramUniform1d(program.id(), program.location("u_dx2"), s.dx2);
  glProgramUniform1d(program.id(), program.location("u_dz2"), s.dz2);
  glProgramUniform1d(program.id(), program.location("u_sub_k"), s.sub_k);
  bind(receiver_binding, b.receiver);
  // The sub-steps never write outlets (this step's border and sea), so both buffers must hold them, as
  // the reference's copy of the heights does.
  glMemoryBarrier(GL_ALL_BARRIER_BITS);
  glCopyNamedBufferSubData(b.heights.id(), b.next_heights.id(), 0, 0,
                           static_cast<GLsizeiptr>(b.cells * sizeof(double)));
  for (int step = 0; step < s.substeps; ++step) {
    const bool odd = step % 2 == 1;
    bind(heights_binding, odd ? b.next_heights : b.heights);
    bind(next_heights_binding, odd ? b.heights : b.next_heights);
    glDispatchCompute(static_cast<GLuint>((b.width + 7) / 8), static_cast<GLuint>((b.height + 7) / 8), 1);
    after_pass();
  }
  if (s.substeps % 2 == 1) {
    glMemoryBarrier(GL_ALL_BARRIER_BITS);
    glCopyNamedBufferSubData(b.next_heights.id(), b.heights.id(), 0, 0,
                             static_cast<GLsizeiptr>(b.cells * sizeof(double)));
  }
}

std::vector<double> StreamPowerGpu::erode_level(std::vector<double>& h,
                                                const terrain::StreamPowerLevel& level,
                                                const terrain::StreamPowerSettings& settings,
                                                const std::function<bool()>& step_done) {
  const int w = level.width, ht = level.height;
  const double dx = level.dx, dz = level.dz;
  const auto count = static_cast<std::size_t>(w) * static_cast<std::size_t>(ht);
  StepSettings s;
  s.time_step = settings.time_step;
  s.erodibility_time = settings.erodibility * settings.time_step;
  s.slope_exponent = settings.slope_exponent;
  s.erode_variant = settings.slope_exponent == 1.0 ? 1 : settings.slope_exponent == 2.0 ? 2 : 0;
  s.limited = std::isfinite(settings.max_slope);
  for (int d = 0; d < 8; ++d) {
    // The reference's distance to a receiver (drainage_network), so the products below are its own.
    const double distance = std::hypot(neighbour_dx[d] * dx, neighbour_dz[d] * dz);
    s.distance_power[static_cast<std::size_t>(d)] = std::pow(distance, settings.slope_exponent);
    s.max_drop[static_cast<std::size_t>(d)] = s.limited ? settings.max_slope * distance : 0.0;
  }
  const terrain::DiffusionSchedule diffusion =
      terrain::diffusion_schedule(settings.diffusion, settings.time_step, dx, dz);
  s.substeps = diffusion.substeps;
  s.sub_k = diffusion.sub_time * settings.diffusion;
  s.dx2 = dx * dx;
  s.dz2 = dz * dz;
  // A drainage area is a whole number of cells, so (A - excess)^m comes from a table the CPU fills with
  // std::pow as the reference evaluates it (its sums of cell areas are exact where dx dz has few
  // mantissa bits). A coarse level counts each cell's own area as one finest cell, like the reference.
  const double cell_area = dx * dz;
  std::vector<double> area_power(count + 1, 0.0);
  for (std::size_t c = 1; c <= count; ++c)
    area_power[c] =
        std::pow(static_cast<double>(c) * cell_area - level.own_area_excess, settings.area_exponent);

  Buffers& b = buffers_for(w, ht);
  upload_heights(b, h);
  set_distances(dx, dz);
  set_sea_level(settings.sea_level);
  b.rate.update(0, count * sizeof(double), level.uplift_rate->data());
  b.area_power.update(0, area_power.size() * sizeof(double), area_power.data());
  bool any_step = false;
  int levels = 0;  // of the previous step's network: the next fill starts from it
  for (int step = 0; step < level.steps; ++step) {
    const int passes = fill(b, levels);
    phase_done(timings_.fill);
    levels = order_levels(b, settings.deposit_in_depressions);
    phase_done(timings_.levels);
    accumulate_area(b, levels);
    phase_done(timings_.area);
    erode(b, levels, s);
    phase_done(timings_.erode);
    diffuse(b, s);
    phase_done(timings_.diffuse);
    any_step = true;
    ++timings_.steps;
    timings_.fill_passes += passes;
    timings_.level_passes += levels;
    timings_.diffusion_passes += s.substeps;
    if (!step_done()) break;
  }
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  gl::check_errors("stream power erosion");
  h = b.heights.read<double>(count);
  std::vector<double> area;
  if (any_step) {
    const std::vector<std::uint32_t> cells = b.area.read<std::uint32_t>(count);
    area.resize(count);
    for (std::size_t c = 0; c < count; ++c) area[c] = static_cast<double>(cells[c]) * cell_area;
  }
  return area;
}

void StreamPowerGpu::run(terrain::TerrainMaps& maps, const ParameterValues& v,
                         const terrain::StageProgress& progress) {
  if (timing_) {
    glFinish();
    phase_start_ = process_ms();
  }
  // The heights stay on the GPU within a level: the watch, which expects each step's, is not called.
  auto watch = std::exchange(maps.watch, {});
  try {
    terrain::run_stream_power(
        maps, v, progress,
        [this](std::vector<double>& h, const terrain::StreamPowerLevel& level,
               const terrain::StreamPowerSettings& settings, const std::function<bool()>& step_done) {
          return erode_level(h, level, settings, step_done);
        });
  } catch (...) {
    maps.watch = std::move(watch);
    throw;
  }
  maps.watch = std::move(watch);
}

StreamPowerGpu::Network StreamPowerGpu::network(const std::vector<double>& heights, int width, int height,
                                                double spacing_x, double spacing_z, double sea_level) {
  if (width < 3 || height < 3 ||
      heights.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw Error("stream power (GPU): network needs at least 3 x 3 heights of the grid's size");
  Buffers& b = buffers_for(width, height);
  upload_heights(b, heights);
  set_sea_level(sea_level);
  Network net;
  net.fill_passes = fill(b, 0);
  set_distances(spacing_x, spacing_z);
  net.levels = order_levels(b, false);
  accumulate_area(b, net.levels);
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  net.filled = b.fill_a.read<double>(b.cells);
  const std::vector<std::uint32_t> direction = b.receiver.read<std::uint32_t>(b.cells);
  net.area_cells = b.area.read<std::uint32_t>(b.cells);
  net.receiver.resize(b.cells);
  for (std::size_t c = 0; c < b.cells; ++c) {
    const auto i = static_cast<int>(c % static_cast<std::size_t>(width)),
               j = static_cast<int>(c / static_cast<std::size_t>(width));
    const std::uint32_t d = direction[c];
    net.receiver[c] =
        d == outlet ? static_cast<std::int32_t>(c) : (j + neighbour_dz[d]) * width + (i + neighbour_dx[d]);
  }
  gl::check_errors("stream power network");
  return net;
}

}  // namespace relief::render
