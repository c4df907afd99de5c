// A room above runs/low: it may include runs/low.
#pragma once
#include "runs/low/low.h"
