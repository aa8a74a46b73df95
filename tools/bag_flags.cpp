#include "bag_flags.h"

#include "cfear/error.h"

namespace cfear::cli {

void applyBagFlags(const Args& args, InputSpec& spec) {
  const bool bag = !spec.simulation && isBagPath(spec.folder);
  for (const char* flag : {"--topic", "--gt-topic"}) {
    if (!args.has(flag)) continue;
    if (!bag) throw Error("", std::string(flag) + " is for a ROS bag input (.bag or .db3)");
    if (args.text(flag, "").empty()) throw Error("", std::string(flag) + " needs a topic name");
  }
  spec.bag.scan_topic = args.text("--topic", spec.bag.scan_topic);
  spec.bag.gt_topic = args.text("--gt-topic", spec.bag.gt_topic);
}

}  // namespace cfear::cli
