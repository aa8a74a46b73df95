#include "cfear/dataset_kind.h"

#include "cfear/enum_names.h"
#include "cfear/error.h"

namespace cfear {
namespace {
constexpr EnumNames<DatasetKind, 6> kDatasetNames{{{DatasetKind::kAuto, "auto"},
                                                   {DatasetKind::kOxford, "oxford"},
                                                   {DatasetKind::kBoreas, "boreas"},
                                                   {DatasetKind::kMulran, "mulran"},
                                                   {DatasetKind::kRadiate, "radiate"},
                                                   {DatasetKind::kBag, "bag"}}};
}  // namespace

DatasetKind datasetKindFromName(const std::string& name) {
  if (const auto kind = valueNamed(name, kDatasetNames)) return *kind;
  throw Error("", "unknown dataset '" + name + "' (expected " + nameList(kDatasetNames) + ")");
}

std::string datasetKindName(DatasetKind kind) { return nameOf(kind, kDatasetNames, "auto"); }

}  // namespace cfear
