#include "oracle/raycast/range_sensor.hpp"
