#include "io/xdmf.hpp"

#include <sstream>

namespace brittle {

std::string xdmf_document(const std::string& h5_name, int nx, int ny, const std::vector<XdmfSnapshot>& snapshots) {
  std::ostringstream x;
  x.precision(17);
  const std::string nodes = "1 " + std::to_string(ny) + " " + std::to_string(nx);
  auto item = [&](const std::string& dataset, int components, int precision) {
    x << "          <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"" << precision << "\" Dimensions=\""
      << nodes << (components == 1 ? "" : " " + std::to_string(components)) << "\">" << h5_name << ":" << dataset
      << "</DataItem>\n";
  };
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n  <Domain>\n"
    << "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& snap : snapshots) {
    x << "      <Grid Name=\"t=" << snap.time << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << snap.time << "\"/>\n"
      << "        <Topology TopologyType=\"3DSMesh\" Dimensions=\"" << nodes << "\"/>\n"
      << "        <Geometry GeometryType=\"XYZ\">\n";
    item(xdmf_geometry_dataset(), 3, 8);
    x << "        </Geometry>\n";
    for (const auto& f : snap.fields) {
      x << "        <Attribute Name=\"" << f.name << "\" AttributeType=\"" << (f.components == 1 ? "Scalar" : "Vector")
        << "\" Center=\"Node\">\n";
      item(f.dataset, f.components, f.precision);
      x << "        </Attribute>\n";
    }
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace brittle
