#include "world/octree.hpp"
