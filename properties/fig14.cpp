#include "properties/fig14.hpp"
