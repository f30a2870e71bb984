// The integer hashes of src/relief/core/hash.hpp and noise/basis.hpp, operation for operation.

uint relief_hash_u32(uint x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

uint relief_hash_combine(uint seed, uint value) {
  return relief_hash_u32(seed ^ (value + 0x9e3779b9u + (seed << 6) + (seed >> 2)));
}

uint relief_lattice_hash(uint key, ivec2 p) {
  return relief_hash_u32(relief_hash_combine(relief_hash_combine(key, uint(p.x)), uint(p.y)));
}

uint relief_lattice_hash(uint key, ivec3 p) {
  return relief_hash_u32(relief_hash_combine(relief_lattice_hash(key, p.xy), uint(p.z)));
}

float relief_hash_to_unit_float(uint h) { return float(h >> 8) * (1.0 / 16777216.0); }
float relief_hash_to_signed_float(uint h) { return float(h >> 8) * (2.0 / 16777216.0) - 1.0; }
