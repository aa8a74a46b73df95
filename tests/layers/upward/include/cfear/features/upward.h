#pragma once
// A fixture for tests/layers: a feature header that reaches up into the evaluation. The include
// check must name this file and line; nothing compiles it.
#include "cfear/eval/drift_metric.h"
