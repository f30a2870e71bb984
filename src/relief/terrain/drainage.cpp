#include "relief/terrain/drainage.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <queue>
#include <string>

#include "relief/core/error.hpp"

namespace relief::terrain {

namespace {
struct Offset {
  int x, z;
};
// The D8 neighbours in one fixed order: the order breaks ties between equally steep descents and
// decides which neighbour floods a cell first, so it is part of the result.
constexpr std::array<Offset, 8> neighbours = {
    {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 1}, {-1, 1}, {-1, -1}, {1, -1}}};

// Drainage::step of each neighbour: 1 along x, 2 along z, 3 diagonal.
constexpr std::array<std::uint8_t, 8> step_kind = {1, 2, 1, 2, 3, 3, 3, 3};

// An entry of the priority queue. `sequence` numbers the pushes, so that cells of equal height leave
// the queue in the order they entered it: the result does not depend on the heap's internal layout.
struct Entry {
  float height;
  std::uint32_t sequence;
  std::int32_t cell;
};
struct Later {
  bool operator()(const Entry& a, const Entry& b) const {
    if (a.height != b.height) return a.height > b.height;
    return a.sequence > b.sequence;
  }
};
}  // namespace

void validate(const GridSpacing& spacing) {
  for (const auto& [value, name] : {std::pair{spacing.dx, "dx"}, std::pair{spacing.dz, "dz"}}) {
    if (!std::isfinite(value) || !(value > 0.0)) {
      throw Error(std::string("sample spacing ") + name + " = " + format_shortest(value) +
                  " m is not a finite distance above 0");
    }
  }
}

void require_finite_heights(const HeightField& heights) {
  const std::span<const float> values = heights.values();
  const auto bad = std::find_if(values.begin(), values.end(), [](float h) { return !std::isfinite(h); });
  if (bad == values.end()) return;
  const auto index = static_cast<std::size_t>(bad - values.begin());
  const auto width = static_cast<std::size_t>(heights.width());
  throw Error("height at column " + std::to_string(index % width) + ", row " + std::to_string(index / width) +
              " is " + format_shortest(*bad) + "; the analysis needs finite heights");
}

Drainage analyse_drainage(const HeightField& heights, const GridSpacing& spacing,
                          const DrainageOptions& options) {
  validate(spacing);
  require_finite_heights(heights);
  if (heights.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max())) {
    throw Error("a height map of " + std::to_string(heights.width()) + "x" +
                std::to_string(heights.height()) +
                " samples is too large to analyse (at most 2^31 - 1 cells)");
  }
  const int width = heights.width();
  const int height = heights.height();
  const std::size_t n = heights.size();
  const auto at = [width](int x, int z) {
    return static_cast<std::size_t>(z) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
  };

  Drainage d;
  d.width = width;
  d.height = height;
  d.spacing = spacing;
  d.filled.assign(heights.values().begin(), heights.values().end());
  d.receiver.assign(n, Drainage::no_receiver);
  d.step.assign(n, 0);
  d.step_lengths = {0.0, spacing.dx, spacing.dz, std::hypot(spacing.dx, spacing.dz)};
  d.order.reserve(n);

  // The flood: the border enters the priority queue at its own heights; each cell taken out closes its
  // unvisited neighbours, raising those below it to its height (they drain through it). Raised or equal
  // neighbours go to a FIFO queue that is emptied first (Barnes et al.'s improvement: no heap work inside
  // depressions and flats). Heights leave the queues in non-decreasing order, so the order in which cells
  // are taken out is one in which every cell comes after any strictly lower neighbour and after the cell
  // that flooded it.
  std::vector<std::uint8_t> closed(n, 0);
  std::priority_queue<Entry, std::vector<Entry>, Later> open;
  std::queue<std::int32_t> pit;
  std::uint32_t sequence = 0;
  auto push_border = [&](int x, int z) {
    const std::size_t cell = at(x, z);
    if (closed[cell]) return;
    closed[cell] = 1;
    open.push({d.filled[cell], sequence++, static_cast<std::int32_t>(cell)});
  };
  for (int x = 0; x < width; ++x) {
    push_border(x, 0);
    push_border(x, height - 1);
  }
  for (int z = 0; z < height; ++z) {
    push_border(0, z);
    push_border(width - 1, z);
  }
  std::size_t sea_cells = 0;
  if (options.sea_level) {
    for (int z = 0; z < height; ++z)
      for (int x = 0; x < width; ++x)
        if (static_cast<double>(d.filled[at(x, z)]) <= *options.sea_level) {
          // An outlet at the water's surface: rivers fall to the sea, not to its floor.
          d.filled[at(x, z)] = static_cast<float>(*options.sea_level);
          push_border(x, z);
          ++sea_cells;
        }
  }
  const auto is_sea = [&](std::size_t cell) {
    return options.sea_level && static_cast<double>(heights.values()[cell]) <= *options.sea_level;
  };
  // The cell that flooded each cell: the receiver of cells that have no lower neighbour. Border cells are
  // closed before the flood and keep no_receiver.
  std::vector<std::int32_t>& flooded_by = d.receiver;
  while (!open.empty() || !pit.empty()) {
    std::int32_t cell = 0;
    if (!pit.empty()) {
      cell = pit.front();
      pit.pop();
    } else {
      cell = open.top().cell;
      open.pop();
    }
    d.order.push_back(cell);
    const int x = cell % width;
    const int z = cell / width;
    const float level = d.filled[static_cast<std::size_t>(cell)];
    for (std::size_t k = 0; k < neighbours.size(); ++k) {
      const int nx = x + neighbours[k].x;
      const int nz = z + neighbours[k].z;
      if (nx < 0 || nz < 0 || nx >= width || nz >= height) continue;
      const std::size_t next = at(nx, nz);
      if (closed[next]) continue;
      closed[next] = 1;
      flooded_by[next] = cell;
      d.step[next] = step_kind[k];
      if (d.filled[next] <= level) {
        d.filled[next] = level;
        pit.push(static_cast<std::int32_t>(next));
      } else {
        // Over 2^32 pushes would need more cells than an int32 index holds; the count cannot wrap.
        open.push({d.filled[next], sequence++, static_cast<std::int32_t>(next)});
      }
    }
  }

  // D8 on the filled surface: the steepest strictly downhill neighbour, its drop over the distance
  // between the cell centres (diagonals sqrt(dx² + dz²)). Where no neighbour is lower the flood parent
  // stays: it is no higher and was taken out earlier, so receivers always point to cells earlier in
  // `order` and no chain can loop.
  std::array<double, 8> distance{};
  for (std::size_t k = 0; k < neighbours.size(); ++k) distance[k] = d.step_lengths[step_kind[k]];
  for (int z = 1; z + 1 < height; ++z) {
    for (int x = 1; x + 1 < width; ++x) {
      const std::size_t cell = at(x, z);
      if (is_sea(cell)) continue;
      const double h = d.filled[cell];
      double steepest = 0.0;
      std::size_t best = neighbours.size();
      for (std::size_t k = 0; k < neighbours.size(); ++k) {
        const std::size_t next = at(x + neighbours[k].x, z + neighbours[k].z);
        const double drop = h - static_cast<double>(d.filled[next]);
        if (drop <= 0.0) continue;
        const double slope = drop / distance[k];
        if (slope > steepest) {
          steepest = slope;
          best = k;
        }
      }
      if (best < neighbours.size()) {
        d.receiver[cell] = static_cast<std::int32_t>(at(x + neighbours[best].x, z + neighbours[best].z));
        d.step[cell] = step_kind[best];
      }
    }
  }

  // Donors before receivers: the reverse of the flood order.
  d.area.assign(n, spacing.dx * spacing.dz);
  d.upstream_length.assign(n, 0.0);
  for (auto it = d.order.rbegin(); it != d.order.rend(); ++it) {
    const std::int32_t cell = *it;
    const std::int32_t to = d.receiver[static_cast<std::size_t>(cell)];
    if (to == Drainage::no_receiver) continue;
    const auto c = static_cast<std::size_t>(cell);
    const auto r = static_cast<std::size_t>(to);
    d.area[r] += d.area[c];
    d.upstream_length[r] = std::max(d.upstream_length[r], d.upstream_length[c] + d.step_length(cell));
  }

  d.outlet_distance.assign(n, 0.0);
  for (const std::int32_t cell : d.order) {  // receivers first
    const std::int32_t to = d.receiver[static_cast<std::size_t>(cell)];
    if (to == Drainage::no_receiver) continue;
    d.outlet_distance[static_cast<std::size_t>(cell)] =
        d.outlet_distance[static_cast<std::size_t>(to)] + d.step_length(cell);
  }

  d.in_depression.assign(n, 0);
  std::size_t raised = 0;
  const std::span<const float> original = heights.values();
  for (std::size_t i = 0; i < n; ++i) {
    if (is_sea(i)) continue;
    if (static_cast<double>(d.filled[i]) - static_cast<double>(original[i]) >
        options.depression_tolerance_m) {
      d.in_depression[i] = 1;
      ++raised;
    }
  }
  d.depression_fraction =
      n > sea_cells ? static_cast<double>(raised) / static_cast<double>(n - sea_cells) : 0.0;
  return d;
}

}  // namespace relief::terrain
