#include "world/capture.hpp"
