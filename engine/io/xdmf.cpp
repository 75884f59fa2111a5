#include "io/xdmf.hpp"

#include <sstream>

namespace brittle {

std::string xdmf_document(const std::string& h5_name, int nx, int ny, const std::vector<XdmfSnapshot>& snapshots) {
  std::ostringstream x;
  x.precision(17);
  const std::string dims = std::to_string(ny) + " " + std::to_string(nx);
  auto item = [&](const std::string& dataset, const std::string& dimensions, int precision) {
    x << "          <DataItem Format=\"HDF\" NumberType=\"Float\" Precision=\"" << precision << "\" Dimensions=\""
      << dimensions << "\">" << h5_name << ":" << dataset << "</DataItem>\n";
  };
  x << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"2.0\">\n  <Domain>\n"
    << "    <Grid Name=\"snapshots\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& snap : snapshots) {
    x << "      <Grid Name=\"t=" << snap.time << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << snap.time << "\"/>\n"
      << "        <Topology TopologyType=\"2DSMesh\" Dimensions=\"" << dims << "\"/>\n"
      << "        <Geometry GeometryType=\"X_Y\">\n";
    item("/grid/x", dims, 8);
    item("/grid/y", dims, 8);
    x << "        </Geometry>\n";
    for (const auto& f : snap.fields) {
      x << "        <Attribute Name=\"" << f.name << "\" AttributeType=\"" << (f.components == 1 ? "Scalar" : "Vector")
        << "\" Center=\"Node\">\n";
      item(f.dataset, f.components == 1 ? dims : dims + " " + std::to_string(f.components), f.precision);
      x << "        </Attribute>\n";
    }
    x << "      </Grid>\n";
  }
  x << "    </Grid>\n  </Domain>\n</Xdmf>\n";
  return x.str();
}

}  // namespace brittle
