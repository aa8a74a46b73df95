// The ROS 1 side of a build made without Debian's librosbag-storage-dev: every .bag is refused
// with one line that says why (src/CMakeLists.txt picks this file or ros1_bag.cpp).
#include "cfear/datasets/bag_sequence.h"
#include "cfear/error.h"
#include "datasets/bag_io.h"

namespace cfear::detail {

namespace {
const char* const kNoRos1 =
    "this build has no ROS 1 bag support (librosbag-storage-dev was not found when it was built)";
}  // namespace

std::unique_ptr<BagMessages> openRos1Messages(const std::string& bag_path) {
  throw Error(bag_path, kNoRos1);
}

std::unique_ptr<BagSink> createRos1Sink(const std::string&, const std::string& where) {
  throw Error(where, kNoRos1);
}

}  // namespace cfear::detail

namespace cfear {
bool haveRos1Bags() { return false; }
}  // namespace cfear
