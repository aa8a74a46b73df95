#pragma once
// Which optional fields a point type has, so one template serves PointRadar, PointXYZI and
// PointXYZ alike.
#include <type_traits>
#include <utility>

namespace cfear::detail {

template <typename PointT, typename = void>
struct HasTimeOffset : std::false_type {};
template <typename PointT>
struct HasTimeOffset<PointT, std::void_t<decltype(std::declval<PointT&>().time_offset_s)>>
    : std::true_type {};

template <typename PointT, typename = void>
struct HasIntensity : std::false_type {};
template <typename PointT>
struct HasIntensity<PointT, std::void_t<decltype(std::declval<PointT&>().intensity)>>
    : std::true_type {};

}  // namespace cfear::detail
