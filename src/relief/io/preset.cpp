#include "relief/io/preset.hpp"
