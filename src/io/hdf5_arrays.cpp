// Typed datasets and strings on top of hdf5_file.hpp.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <numeric>

#include "io/hdf5_file.hpp"
#include "io/io_error.hpp"

namespace wetmix::io::h5 {

namespace {

constexpr unsigned kDeflateLevel = 4;
constexpr hsize_t kChunkBytes = 256 * 1024;

[[noreturn]] void fail(hid_t loc, const std::string& key, const std::string& what) {
  throw IoError(file_name(loc), key, what);
}

// Chunked along the first axis, deflate level 4 (design: frames are compressed).
Handle compressed_layout(const std::vector<hsize_t>& dims, std::size_t element_size) {
  Handle plist(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  hsize_t row = element_size;
  for (std::size_t d = 1; d < dims.size(); ++d) row *= dims[d];
  std::vector<hsize_t> chunk = dims;
  chunk[0] = std::clamp<hsize_t>(kChunkBytes / std::max<hsize_t>(row, 1), 1,
                                 std::max<hsize_t>(dims[0], 1));
  H5Pset_chunk(plist.get(), static_cast<int>(chunk.size()), chunk.data());
  H5Pset_deflate(plist.get(), kDeflateLevel);
  return plist;
}

Handle open_dataset(hid_t loc, const std::string& name) {
  const hid_t d = exists(loc, name) ? H5Dopen2(loc, name.c_str(), H5P_DEFAULT) : -1;
  if (d < 0) fail(loc, name, "dataset missing");
  return {d, H5Dclose};
}

Handle string_type() {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

void write_string_data(hid_t loc, const std::string& name, hid_t space, const char** items) {
  Handle type = string_type();
  Handle set(
      H5Dcreate2(loc, name.c_str(), type.get(), space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      H5Dclose);
  if (!set || H5Dwrite(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, items) < 0)
    fail(loc, name, "cannot write the strings");
}

std::vector<std::string> read_string_data(hid_t loc, const std::string& name) {
  Handle set = open_dataset(loc, name);
  Handle type = string_type();
  Handle space(H5Dget_space(set.get()), H5Sclose);
  Handle stored(H5Dget_type(set.get()), H5Tclose);
  if (H5Tis_variable_str(stored.get()) <= 0) fail(loc, name, "not a variable-length string");
  std::vector<char*> raw(static_cast<std::size_t>(H5Sget_simple_extent_npoints(space.get())));
  if (H5Dread(set.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()) < 0)
    fail(loc, name, "cannot read the strings");
  std::vector<std::string> out;
  for (char* s : raw) out.emplace_back(s ? s : "");
  H5Dvlen_reclaim(type.get(), space.get(), H5P_DEFAULT, raw.data());
  return out;
}

}  // namespace

template <class T>
void write_array(hid_t loc, const std::string& name, const T* data,
                 const std::vector<hsize_t>& dims, bool compress) {
  std::vector<hsize_t> max_dims = dims;
  if (compress) max_dims[0] = H5S_UNLIMITED;
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max_dims.data()),
               H5Sclose);
  Handle layout = compress ? compressed_layout(dims, sizeof(T))
                           : Handle(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  Handle set(H5Dcreate2(loc, name.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, layout.get(),
                        H5P_DEFAULT),
             H5Dclose);
  if (!set) fail(loc, name, "cannot create the dataset");
  const hsize_t count =
      std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<hsize_t>());
  if (count > 0 && H5Dwrite(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)
    fail(loc, name, "cannot write the dataset");
}

std::vector<hsize_t> shape(hid_t loc, const std::string& name) {
  Handle set = open_dataset(loc, name);
  Handle space(H5Dget_space(set.get()), H5Sclose);
  std::vector<hsize_t> dims(static_cast<std::size_t>(H5Sget_simple_extent_ndims(space.get())));
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return dims;
}

template <class T>
void read_array(hid_t loc, const std::string& name, T* out, const std::vector<hsize_t>& dims) {
  const auto stored = shape(loc, name);
  if (stored != dims)
    fail(loc, name,
         fmt::format("shape is [{}], expected [{}]", fmt::join(stored, ", "),
                     fmt::join(dims, ", ")));
  Handle set = open_dataset(loc, name);
  const hsize_t count =
      std::accumulate(dims.begin(), dims.end(), hsize_t{1}, std::multiplies<hsize_t>());
  if (count > 0 && H5Dread(set.get(), native_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT, out) < 0)
    fail(loc, name, "cannot read the dataset");
}

template <class T>
std::vector<T> read_vector(hid_t loc, const std::string& name) {
  const auto dims = shape(loc, name);
  if (dims.size() != 1) fail(loc, name, "expected a 1-D dataset");
  std::vector<T> out(dims[0]);
  read_array(loc, name, out.data(), dims);
  return out;
}

#define WETMIX_IO_ARRAY(T)                                                                       \
  template void write_array<T>(hid_t, const std::string&, const T*, const std::vector<hsize_t>&, \
                               bool);                                                            \
  template void read_array<T>(hid_t, const std::string&, T*, const std::vector<hsize_t>&);       \
  template std::vector<T> read_vector<T>(hid_t, const std::string&);
WETMIX_IO_ARRAY(double)
WETMIX_IO_ARRAY(std::int32_t)
WETMIX_IO_ARRAY(std::uint32_t)
WETMIX_IO_ARRAY(std::uint8_t)
WETMIX_IO_ARRAY(std::uint64_t)
#undef WETMIX_IO_ARRAY

void write_string(hid_t loc, const std::string& name, const std::string& text) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const char* item = text.c_str();
  write_string_data(loc, name, space.get(), &item);
}

std::string read_string(hid_t loc, const std::string& name) {
  auto items = read_string_data(loc, name);
  if (items.size() != 1) fail(loc, name, "expected one string");
  return items[0];
}

void write_strings(hid_t loc, const std::string& name, const std::vector<std::string>& items) {
  const hsize_t n = items.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose);
  std::vector<const char*> raw;
  for (const auto& s : items) raw.push_back(s.c_str());
  if (n == 0) {
    Handle type = string_type();
    Handle set(H5Dcreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT,
                          H5P_DEFAULT),
               H5Dclose);
    if (!set) fail(loc, name, "cannot create the dataset");
    return;
  }
  write_string_data(loc, name, space.get(), raw.data());
}

std::vector<std::string> read_strings(hid_t loc, const std::string& name) {
  if (shape(loc, name).size() != 1) fail(loc, name, "expected a 1-D list of strings");
  auto items = shape(loc, name)[0] == 0 ? std::vector<std::string>{} : read_string_data(loc, name);
  return items;
}

void write_string_attribute(hid_t loc, const std::string& name, const std::string& value) {
  Handle type = string_type();
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (has_attribute(loc, name)) H5Adelete(loc, name.c_str());
  Handle attr(H5Acreate2(loc, name.c_str(), type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
              H5Aclose);
  const char* item = value.c_str();
  if (!attr || H5Awrite(attr.get(), type.get(), &item) < 0)
    fail(loc, name, "cannot write the attribute");
}

std::string read_string_attribute(hid_t loc, const std::string& name) {
  if (!has_attribute(loc, name)) fail(loc, name, "attribute missing");
  Handle attr(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle type = string_type();
  Handle stored(H5Aget_type(attr.get()), H5Tclose);
  char* raw = nullptr;
  if (H5Tis_variable_str(stored.get()) <= 0 || H5Aread(attr.get(), type.get(), &raw) < 0)
    fail(loc, name, "attribute is not a variable-length string");
  std::string value = raw ? raw : "";
  H5free_memory(raw);
  return value;
}

}  // namespace wetmix::io::h5
