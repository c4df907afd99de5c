// A room low in the graph that includes one above it: the include check must refuse it.
#pragma once
#include "common/maths.h"
#include "runs/high/high.h"
