#include "cfear/pcl/pcd_io.h"

#include <pcl/io/pcd_io.h>

#include "cfear/error.h"
#include "cfear/io/atomic_file.h"

namespace cfear {

void savePcdAtomically(const std::string& path, const pcl::PointCloud<PointRadar>& cloud,
                       PcdEncoding encoding) {
  AtomicFile file(path);
  pcl::PCDWriter writer;
  const int status =
      cloud.empty()
          // PCL refuses to write an empty cloud in binary; ASCII keeps a valid header.
          ? writer.writeASCII(file.tempPath(), cloud)
          : writer.write(file.tempPath(), cloud, encoding == PcdEncoding::kBinary);
  if (status != 0) throw Error(path, "cannot write PCD file");
  file.commit();
}

void loadPcd(const std::string& path, pcl::PointCloud<PointRadar>& cloud) {
  pcl::PCDReader reader;
  if (reader.read(path, cloud) != 0) throw Error(path, "cannot read PCD file");
}

}  // namespace cfear
