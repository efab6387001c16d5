#include "io/point_cloud.hpp"
