#pragma once
#include "sim/runner.h"
