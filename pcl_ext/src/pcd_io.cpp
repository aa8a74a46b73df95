#include "cfear/pcl/pcd_io.h"

#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>

#include "cfear/error.h"
#include "cfear/io/atomic_file.h"
#include "cfear/io/pcd_file_check.h"
#include "cfear/pcl/surface_cloud.h"

namespace cfear {

namespace {

// PCL reports I/O trouble by printing its own stderr lines and sometimes by throwing
// pcl::IOException (a full disk at posix_fallocate); the tools promise one line naming the file.
// So PCL is kept quiet while it reads or writes, and its exceptions become cfear::Error.
template <typename Call>
int quietPcl(const std::string& path, const char* failure, Call call) {
  const auto level = pcl::console::getVerbosityLevel();
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  int status = -1;
  bool threw = false;
  try {
    status = call();
  } catch (const std::exception&) {
    threw = true;  // PCL's text names no file; `failure` and the path say it all
  }
  pcl::console::setVerbosityLevel(level);
  if (threw) throw Error(path, failure);
  return status;
}

template <typename PointT>
void saveAtomically(const std::string& path, const pcl::PointCloud<PointT>& cloud,
                    PcdEncoding encoding) {
  AtomicFile file(path);
  pcl::PCDWriter writer;
  const int status = quietPcl(path, "cannot write PCD file (disk full?)", [&] {
    return cloud.empty()
               // PCL refuses to write an empty cloud in binary; ASCII keeps a valid header.
               ? writer.writeASCII(file.tempPath(), cloud)
               : writer.write(file.tempPath(), cloud, encoding == PcdEncoding::kBinary);
  });
  if (status != 0) throw Error(path, "cannot write PCD file (disk full?)");
  if (checkPcdFile(file.tempPath(), path).points != cloud.size())
    throw Error(path, "PCD file incomplete after writing (disk full?)");
  file.commit();
}

// PCL's reader crashes on some files that are not PCD files, and binds a reference to the
// first point of an empty cloud (UBSan); neither reaches it.
template <typename PointT>
void loadChecked(const std::string& path, pcl::PointCloud<PointT>& cloud) {
  if (checkPcdFile(path, path).points == 0) {
    cloud.clear();
    return;
  }
  pcl::PCDReader reader;
  if (quietPcl(path, "cannot read PCD file (damaged)", [&] { return reader.read(path, cloud); }) !=
      0)
    throw Error(path, "cannot read PCD file (not a PCD file of these fields)");
}

}  // namespace

void savePcdAtomically(const std::string& path, const pcl::PointCloud<PointRadar>& cloud,
                       PcdEncoding encoding) {
  saveAtomically(path, cloud, encoding);
}

void loadPcd(const std::string& path, pcl::PointCloud<PointRadar>& cloud) {
  loadChecked(path, cloud);
}

void saveSurfacePcd(const std::string& path, const std::vector<SurfaceFeature>& features) {
  pcl::PointCloud<PointSurface> cloud;
  toPointCloud(features, cloud);
  saveAtomically(path, cloud, PcdEncoding::kBinary);
}

std::vector<SurfaceFeature> loadSurfacePcd(const std::string& path) {
  pcl::PointCloud<PointSurface> cloud;
  loadChecked(path, cloud);
  return toSurfaceFeatures(cloud);
}

}  // namespace cfear
