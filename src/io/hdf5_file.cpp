#include "io/hdf5_file.hpp"

#include "io/io_error.hpp"

namespace wetmix::io::h5 {

namespace {

// HDF5 prints its error stack to stderr by default; our errors say it in one line.
void silence_hdf5() {
  static const bool done = [] {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    return true;
  }();
  (void)done;
}

[[noreturn]] void fail(hid_t loc, const std::string& key, const std::string& what) {
  throw IoError(file_name(loc), key, what);
}

}  // namespace

Handle& Handle::operator=(Handle&& o) noexcept {
  if (this != &o) {
    reset();
    id_ = std::exchange(o.id_, H5I_INVALID_HID);
    closer_ = o.closer_;
  }
  return *this;
}

void Handle::reset() {
  if (id_ >= 0 && closer_) closer_(id_);
  id_ = H5I_INVALID_HID;
}

Handle create_file(const std::string& path) {
  silence_hdf5();
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f < 0) throw IoError(path, "file", "cannot create the HDF5 file");
  return {f, H5Fclose};
}

Handle open_file(const std::string& path, bool writable) {
  silence_hdf5();
  const hid_t f = H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw IoError(path, "file", "cannot open as HDF5 (missing, or not an HDF5 file)");
  return {f, H5Fclose};
}

void close_file(Handle& file) {
  const std::string name = file_name(file.get());
  if (H5Fclose(file.release()) < 0) throw IoError(name, "file", "closing failed (disk full?)");
}

void flush(hid_t file) {
  if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) fail(file, "file", "H5Fflush failed");
}

Handle create_group(hid_t loc, const std::string& name) {
  const hid_t g = H5Gcreate2(loc, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0) fail(loc, name, "cannot create the group");
  return {g, H5Gclose};
}

Handle open_group(hid_t loc, const std::string& name) {
  const hid_t g = exists(loc, name) ? H5Gopen2(loc, name.c_str(), H5P_DEFAULT) : -1;
  if (g < 0) fail(loc, name, "group missing");
  return {g, H5Gclose};
}

bool exists(hid_t loc, const std::string& name) {
  return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0;
}

void remove(hid_t loc, const std::string& name) {
  if (H5Ldelete(loc, name.c_str(), H5P_DEFAULT) < 0) fail(loc, name, "cannot delete the link");
}

std::vector<std::string> children(hid_t loc) {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5L_info_t*, void* out) -> herr_t {
    static_cast<std::vector<std::string>*>(out)->emplace_back(name);
    return 0;
  };
  hsize_t index = 0;
  if (H5Literate(loc, H5_INDEX_NAME, H5_ITER_INC, &index, collect, &names) < 0)
    fail(loc, ".", "cannot list the group");
  return names;
}

std::string file_name(hid_t loc) {
  const ssize_t n = H5Fget_name(loc, nullptr, 0);
  if (n <= 0) return "<hdf5>";
  std::string name(static_cast<std::size_t>(n) + 1, '\0');
  H5Fget_name(loc, name.data(), name.size());
  name.resize(static_cast<std::size_t>(n));
  return name;
}

template <>
hid_t native_type<double>() {
  return H5T_NATIVE_DOUBLE;
}
template <>
hid_t native_type<std::int32_t>() {
  return H5T_NATIVE_INT32;
}
template <>
hid_t native_type<std::uint32_t>() {
  return H5T_NATIVE_UINT32;
}
template <>
hid_t native_type<std::uint8_t>() {
  return H5T_NATIVE_UINT8;
}
template <>
hid_t native_type<std::uint64_t>() {
  return H5T_NATIVE_UINT64;
}

bool has_attribute(hid_t loc, const std::string& name) {
  return H5Aexists(loc, name.c_str()) > 0;
}

template <class T>
void write_attribute(hid_t loc, const std::string& name, T value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (has_attribute(loc, name)) H5Adelete(loc, name.c_str());
  Handle attr(
      H5Acreate2(loc, name.c_str(), native_type<T>(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  if (!attr || H5Awrite(attr.get(), native_type<T>(), &value) < 0)
    fail(loc, name, "cannot write the attribute");
}

template <class T>
T read_attribute(hid_t loc, const std::string& name) {
  if (!has_attribute(loc, name)) fail(loc, name, "attribute missing");
  Handle attr(H5Aopen(loc, name.c_str(), H5P_DEFAULT), H5Aclose);
  Handle space(H5Aget_space(attr.get()), H5Sclose);
  T value{};
  if (H5Sget_simple_extent_npoints(space.get()) != 1 ||
      H5Aread(attr.get(), native_type<T>(), &value) < 0)
    fail(loc, name, "attribute is not a single number of the expected type");
  return value;
}

template void write_attribute<double>(hid_t, const std::string&, double);
template void write_attribute<std::uint32_t>(hid_t, const std::string&, std::uint32_t);
template void write_attribute<std::uint64_t>(hid_t, const std::string&, std::uint64_t);
template double read_attribute<double>(hid_t, const std::string&);
template std::uint32_t read_attribute<std::uint32_t>(hid_t, const std::string&);
template std::uint64_t read_attribute<std::uint64_t>(hid_t, const std::string&);

}  // namespace wetmix::io::h5
