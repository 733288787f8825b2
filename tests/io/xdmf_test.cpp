// particles.xdmf is well-formed XDMF 3 (parsed with libxml2), and every dataset
// it references exists in particles.h5 with the declared shape and type.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <libxml/parser.h>
#include <libxml/tree.h>

#include <set>
#include <sstream>

#include "io/frame_writer.hpp"
#include "io_test_support.hpp"

using namespace wetmix;
using namespace wetmix::testing;
namespace fs = std::filesystem;

namespace {

std::string attribute(xmlNode* node, const char* name) {
  xmlChar* v = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  std::string out = v ? reinterpret_cast<const char*>(v) : "";
  xmlFree(v);
  return out;
}

std::string name_of(xmlNode* node) {
  return reinterpret_cast<const char*>(node->name);
}

std::vector<xmlNode*> elements(xmlNode* parent, const std::string& name) {
  std::vector<xmlNode*> out;
  for (xmlNode* c = parent->children; c; c = c->next)
    if (c->type == XML_ELEMENT_NODE && name_of(c) == name) out.push_back(c);
  return out;
}

xmlNode* only(xmlNode* parent, const std::string& name) {
  auto found = elements(parent, name);
  EXPECT_EQ(found.size(), 1u) << name << " under " << name_of(parent);
  return found.empty() ? nullptr : found[0];
}

// The DataItem's "file:/path" exists with the declared Dimensions, NumberType
// and Precision. Returns its Dimensions.
std::vector<hsize_t> check_data_item(xmlNode* item, const fs::path& xdmf_dir) {
  EXPECT_EQ(attribute(item, "Format"), "HDF");
  xmlChar* content = xmlNodeGetContent(item);
  const std::string ref = reinterpret_cast<const char*>(content);
  xmlFree(content);
  const auto colon = ref.find(':');
  EXPECT_NE(colon, std::string::npos) << ref;
  const fs::path file = xdmf_dir / ref.substr(0, colon);
  const std::string dataset = ref.substr(colon + 1);
  std::vector<hsize_t> declared;
  std::istringstream dims(attribute(item, "Dimensions"));
  for (hsize_t d; dims >> d;) declared.push_back(d);

  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  const hid_t set = H5Dopen2(f, dataset.c_str(), H5P_DEFAULT);
  EXPECT_GE(set, 0) << ref;
  const hid_t space = H5Dget_space(set), type = H5Dget_type(set);
  std::vector<hsize_t> stored(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space)));
  H5Sget_simple_extent_dims(space, stored.data(), nullptr);
  EXPECT_EQ(stored, declared) << ref;
  const std::string number_type = attribute(item, "NumberType");
  if (number_type == "Float") {
    EXPECT_EQ(H5Tget_class(type), H5T_FLOAT) << ref;
  } else {
    EXPECT_EQ(H5Tget_class(type), H5T_INTEGER) << ref;
    EXPECT_EQ(H5Tget_sign(type), number_type == "Int" ? H5T_SGN_2 : H5T_SGN_NONE) << ref;
    EXPECT_TRUE(number_type == "Int" || number_type == "UInt") << number_type;
  }
  EXPECT_EQ(std::to_string(H5Tget_size(type)), attribute(item, "Precision")) << ref;
  H5Tclose(type);
  H5Sclose(space);
  H5Dclose(set);
  H5Fclose(f);
  return declared;
}

// Checks one frame grid; returns the set of attribute names.
std::set<std::string> check_grid(xmlNode* grid, const fs::path& dir, std::size_t count,
                                 double time) {
  EXPECT_EQ(std::stod(attribute(only(grid, "Time"), "Value")), time);
  xmlNode* topology = only(grid, "Topology");
  EXPECT_EQ(attribute(topology, "TopologyType"), "Polyvertex");
  EXPECT_EQ(attribute(topology, "NumberOfElements"), std::to_string(count));
  xmlNode* geometry = only(grid, "Geometry");
  EXPECT_EQ(attribute(geometry, "GeometryType"), "XYZ");
  EXPECT_EQ(check_data_item(only(geometry, "DataItem"), dir), (std::vector<hsize_t>{count, 3}));
  std::set<std::string> names;
  for (xmlNode* a : elements(grid, "Attribute")) {
    names.insert(attribute(a, "Name"));
    EXPECT_EQ(attribute(a, "Center"), "Node");
    const auto dims = check_data_item(only(a, "DataItem"), dir);
    EXPECT_EQ(attribute(a, "AttributeType"), dims.size() == 2 ? "Vector" : "Scalar");
    EXPECT_EQ(dims.at(0), count);
  }
  return names;
}

}  // namespace

TEST(Xdmf, EveryReferencedDatasetExistsWithItsDeclaredShapeAndType) {
  TempDir dir;
  const std::vector<std::size_t> counts{0, 12, 25};  // particles are poured in
  const std::vector<double> times{0.0, 0.025, 0.1 / 3.0};
  io::FrameWriter writer(dir.path(), {"text", {"sand", "pebble"}, "fp"});
  for (std::size_t k = 0; k < counts.size(); ++k)
    writer.write_frame(times[k], k, random_particles(counts[k], 7));
  writer.close();

  xmlDoc* doc = xmlReadFile((dir.path() / "particles.xdmf").c_str(), nullptr, XML_PARSE_NONET);
  ASSERT_NE(doc, nullptr) << "not well-formed XML";
  xmlNode* root = xmlDocGetRootElement(doc);
  EXPECT_EQ(name_of(root), "Xdmf");
  EXPECT_EQ(attribute(root, "Version"), "3.0");
  xmlNode* collection = only(only(root, "Domain"), "Grid");
  ASSERT_NE(collection, nullptr);
  EXPECT_EQ(attribute(collection, "GridType"), "Collection");
  EXPECT_EQ(attribute(collection, "CollectionType"), "Temporal");
  const auto grids = elements(collection, "Grid");
  ASSERT_EQ(grids.size(), 2u) << "the empty first frame is left out";
  for (std::size_t g = 0; g < grids.size(); ++g) {
    const auto names = check_grid(grids[g], dir.path(), counts[g + 1], times[g + 1]);
    EXPECT_EQ(names,
              (std::set<std::string>{"velocity", "angular_velocity", "radius", "material", "id"}));
  }
  xmlFreeDoc(doc);
}

TEST(Xdmf, RewrittenAfterEveryFrame) {
  TempDir dir;
  io::FrameWriter writer(dir.path(), {"text", {"sand"}, "fp"});
  for (std::size_t k = 1; k <= 3; ++k) {
    writer.write_frame(0.1 * static_cast<double>(k), k, random_particles(5, 1));
    EXPECT_FALSE(fs::exists(dir.path() / "particles.xdmf.tmp"));
    xmlDoc* doc = xmlReadFile((dir.path() / "particles.xdmf").c_str(), nullptr, XML_PARSE_NONET);
    ASSERT_NE(doc, nullptr);
    xmlNode* collection = only(only(xmlDocGetRootElement(doc), "Domain"), "Grid");
    EXPECT_EQ(elements(collection, "Grid").size(), k);
    xmlFreeDoc(doc);
  }
}
