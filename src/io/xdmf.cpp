#include "io/xdmf.hpp"

#include <fmt/format.h>

#include "io/atomic_write.hpp"
#include "io/frame_layout.hpp"

namespace wetmix::io {

namespace {

struct Field {
  const char* name;
  const char* attribute_type;  // XDMF AttributeType; empty for the geometry
  const char* number_type;
  int precision;
  int columns;
};

// XDMF 3 model: NumberType Float/Int/UInt with Precision in bytes.
constexpr Field kFields[] = {
    {layout::kVelocity, "Vector", "Float", 8, 3},
    {layout::kAngularVelocity, "Vector", "Float", 8, 3},
    {layout::kRadius, "Scalar", "Float", 8, 1},
    {layout::kMaterial, "Scalar", "Int", 4, 1},
    {layout::kId, "Scalar", "UInt", 4, 1},
};

std::string data_item(const std::string& h5_name, const XdmfFrame& f, const char* dataset,
                      const char* number_type, int precision, int columns) {
  const std::string dims =
      columns > 1 ? fmt::format("{} {}", f.count, columns) : fmt::format("{}", f.count);
  return fmt::format(
      "<DataItem Dimensions=\"{}\" NumberType=\"{}\" Precision=\"{}\" "
      "Format=\"HDF\">{}:/{}/{}/{}</DataItem>",
      dims, number_type, precision, h5_name, layout::kFrames, layout::frame_name(f.index), dataset);
}

std::string grid(const std::string& h5_name, const XdmfFrame& f) {
  std::string out = fmt::format(
      "      <Grid Name=\"frame_{}\" GridType=\"Uniform\">\n"
      "        <Time Value=\"{:.17g}\"/>\n"
      "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"{}\" "
      "NodesPerElement=\"1\"/>\n"
      "        <Geometry GeometryType=\"XYZ\">\n          {}\n        </Geometry>\n",
      layout::frame_name(f.index), f.time, f.count,
      data_item(h5_name, f, layout::kPosition, "Float", 8, 3));
  for (const auto& field : kFields)
    out += fmt::format(
        "        <Attribute Name=\"{}\" AttributeType=\"{}\" Center=\"Node\">\n          {}\n"
        "        </Attribute>\n",
        field.name, field.attribute_type,
        data_item(h5_name, f, field.name, field.number_type, field.precision, field.columns));
  return out + "      </Grid>\n";
}

}  // namespace

std::string xdmf_text(const std::string& h5_name, const std::vector<XdmfFrame>& frames) {
  std::string out =
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<Xdmf Version=\"3.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
      "  <Domain>\n"
      "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& f : frames)
    if (f.count > 0) out += grid(h5_name, f);
  return out + "    </Grid>\n  </Domain>\n</Xdmf>\n";
}

void write_xdmf(const std::filesystem::path& path, const std::string& h5_name,
                const std::vector<XdmfFrame>& frames) {
  atomic_write_text(path, xdmf_text(h5_name, frames));
}

}  // namespace wetmix::io
