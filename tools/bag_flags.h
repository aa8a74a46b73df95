#pragma once
// The flags that read a ROS bag (cfear_odometry, cfear_convert): --topic and --gt-topic name its
// scan and ground-truth topics, as the original CFEAR's /Navtech/Polar and /gt by default
// (--dataset, which names the bag's radar, is the tools' own flag). Given
// for an input that is no bag, they are refused: the run would not be the one asked for.
#include "cfear/run/input_spec.h"
#include "cli_args.h"

namespace cfear::cli {

// Their lines of a tool's usage text (a macro, so that it joins the tool's string literal).
#define CFEAR_BAG_FLAGS                                                                        \
  "  --topic NAME        a ROS bag's scan topic, sensor_msgs/Image (default /Navtech/Polar)\n" \
  "  --gt-topic NAME     a ROS bag's ground truth, nav_msgs/Odometry (default /gt; absent: "   \
  "none)\n"

// Sets spec.bag from the flags; throws cfear::Error naming the flag when the input is no bag.
void applyBagFlags(const Args& args, InputSpec& spec);

}  // namespace cfear::cli
