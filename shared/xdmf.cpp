// XDMF 2 sidecars: light XML that points into the HDF5 file, read by ParaView's XDMF reader.
#include "cosim/xdmf.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>

#include "cosim/errors.hpp"

namespace cosim::xdmf {

namespace {

std::string hdf_item(const std::string& dims, const std::string& ref) {
  return fmt::format(R"(<DataItem Dimensions="{}" NumberType="Float" Precision="8" Format="HDF">{}</DataItem>)", dims,
                     ref);
}

/// A hyperslab of a dataset: start, count per dimension (stride 1), result dimensions `dims`.
std::string slab(const std::string& dims, const std::vector<std::size_t>& start, const std::vector<std::size_t>& count,
                 const std::string& source_dims, const std::string& ref) {
  std::string s, st, c;
  for (std::size_t i = 0; i < start.size(); ++i) {
    s += fmt::format("{} ", start[i]);
    st += "1 ";
    c += fmt::format("{} ", count[i]);
  }
  return fmt::format(
      "<DataItem ItemType=\"HyperSlab\" Dimensions=\"{}\" Type=\"HyperSlab\">\n"
      "          <DataItem Dimensions=\"3 {}\" Format=\"XML\">{} {} {}</DataItem>\n"
      "          {}\n        </DataItem>",
      dims, start.size(), s, st, c, hdf_item(source_dims, ref));
}

void write_atomically(const std::string& path, const std::string& text) {
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    if (!out) throw RunError(path + ": cannot write the XDMF file");
    out << text;
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace

void write_rect_fields(const std::string& xmf_path, const std::string& h5_name, std::size_t nx, std::size_t ny,
                       const std::vector<double>& times, const std::vector<std::string>& fields,
                       const std::vector<std::string>& statics) {
  std::string x = fmt::format(
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n <Domain>\n"
      "  <Grid Name=\"fields\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
  const std::size_t ns = times.size();
  for (std::size_t i = 0; i < ns; ++i) {
    x += fmt::format("   <Grid Name=\"t{}\" GridType=\"Uniform\">\n    <Time Value=\"{}\"/>\n", i, times[i]);
    x += fmt::format("    <Topology TopologyType=\"2DRectMesh\" Dimensions=\"{} {}\"/>\n", ny + 1, nx + 1);
    x += "    <Geometry GeometryType=\"VXVY\">\n";
    x += "      " + hdf_item(std::to_string(nx + 1), h5_name + ":/grid/xf") + "\n";
    x += "      " + hdf_item(std::to_string(ny + 1), h5_name + ":/grid/yf") + "\n    </Geometry>\n";
    for (const auto& f : fields) {
      x += fmt::format("    <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Cell\">\n        ", f);
      x += slab(fmt::format("{} {}", ny, nx), {i, 0, 0}, {1, ny, nx}, fmt::format("{} {} {}", ns, ny, nx),
                h5_name + ":/fields/" + f);
      x += "\n    </Attribute>\n";
    }
    for (const auto& f : statics) {
      x += fmt::format("    <Attribute Name=\"{}\" AttributeType=\"Scalar\" Center=\"Cell\">\n      ", f);
      x += hdf_item(fmt::format("{} {}", ny, nx), h5_name + ":/grid/" + f);
      x += "\n    </Attribute>\n";
    }
    x += "   </Grid>\n";
  }
  x += "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_atomically(xmf_path, x);
}

void write_particles(const std::string& xmf_path, const std::string& h5_name, std::size_t n,
                     const std::vector<double>& times) {
  std::string x = fmt::format(
      "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"2.0\">\n <Domain>\n"
      "  <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n");
  const std::size_t ns = times.size();
  const std::string state = fmt::format("{} {} 3", ns, n), ref = h5_name + ":/particles/state";
  for (std::size_t i = 0; i < ns; ++i) {
    x += fmt::format("   <Grid Name=\"t{}\" GridType=\"Uniform\">\n    <Time Value=\"{}\"/>\n", i, times[i]);
    x += fmt::format("    <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\"/>\n", n);
    x += "    <Geometry GeometryType=\"XY\">\n        ";
    x += slab(fmt::format("{} 2", n), {i, 0, 0}, {1, n, 2}, state, ref) + "\n    </Geometry>\n";
    x += "    <Attribute Name=\"angle\" AttributeType=\"Scalar\" Center=\"Node\">\n        ";
    x += slab(std::to_string(n), {i, 0, 2}, {1, n, 1}, state, ref) + "\n    </Attribute>\n";
    x += "    <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n        ";
    x += slab(std::to_string(n), {0, 0}, {n, 1}, fmt::format("{} 3", n), h5_name + ":/particles/shape") +
         "\n    </Attribute>\n";
    x += "    <Attribute Name=\"body\" AttributeType=\"Scalar\" Center=\"Node\">\n";
    x += fmt::format(
        "      <DataItem Dimensions=\"{}\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">{}:/"
        "particles/body</DataItem>\n    </Attribute>\n",
        n, h5_name);
    x += "   </Grid>\n";
  }
  x += "  </Grid>\n </Domain>\n</Xdmf>\n";
  write_atomically(xmf_path, x);
}

}  // namespace cosim::xdmf
