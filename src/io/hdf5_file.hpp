#pragma once
// A thin layer over the HDF5 C API: owning handles, typed arrays, attributes and
// strings, each failure an IoError naming the file and the object. Only io/
// includes this header; the public API does not expose HDF5 types.

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace wetmix::io::h5 {

// Owns one hid_t and closes it with the matching H5?close.
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle() = default;
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), closer_(o.closer_) {}
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  explicit operator bool() const { return id_ >= 0; }
  void reset();
  hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer closer_ = nullptr;
};

Handle create_file(const std::string& path);  // truncates
Handle open_file(const std::string& path, bool writable);
// Closes the file, reporting a failure (a write that did not reach the disk).
void close_file(Handle& file);
// H5Fflush; makes every object written so far readable after a crash.
void flush(hid_t file);

Handle create_group(hid_t loc, const std::string& name);
Handle open_group(hid_t loc, const std::string& name);
bool exists(hid_t loc, const std::string& name);  // a direct child link of loc
void remove(hid_t loc, const std::string& name);
std::vector<std::string> children(hid_t loc);  // link names, in name order
std::string file_name(hid_t loc);              // the file an object lives in (for errors)

template <class T>
hid_t native_type();

// The first of n rows of three doubles stored contiguously (Eigen::Vector3d,
// std::array<double, 3>); nullptr for an empty vector.
template <class Row>
auto* rows_data(std::vector<Row>& v) {
  return v.empty() ? nullptr : v.front().data();
}
template <class Row>
const auto* rows_data(const std::vector<Row>& v) {
  return v.empty() ? nullptr : v.front().data();
}  // double, int32, uint32, uint8, uint64

// A dataset of shape `dims` (row-major) from `data`; `compress` makes it chunked
// along the first axis (unlimited) and deflated at level 4.
template <class T>
void write_array(hid_t loc, const std::string& name, const T* data,
                 const std::vector<hsize_t>& dims, bool compress);
std::vector<hsize_t> shape(hid_t loc, const std::string& name);
// Reads a whole dataset, checking that its shape is `dims`.
template <class T>
void read_array(hid_t loc, const std::string& name, T* out, const std::vector<hsize_t>& dims);
template <class T>
std::vector<T> read_vector(hid_t loc, const std::string& name);  // any 1-D length

template <class T>
void write_attribute(hid_t loc, const std::string& name, T value);
template <class T>
T read_attribute(hid_t loc, const std::string& name);
bool has_attribute(hid_t loc, const std::string& name);
void write_string_attribute(hid_t loc, const std::string& name, const std::string& value);
std::string read_string_attribute(hid_t loc, const std::string& name);

// Variable-length UTF-8 strings: one (scalar dataset) or a list (1-D dataset).
void write_string(hid_t loc, const std::string& name, const std::string& text);
std::string read_string(hid_t loc, const std::string& name);
void write_strings(hid_t loc, const std::string& name, const std::vector<std::string>& items);
std::vector<std::string> read_strings(hid_t loc, const std::string& name);

}  // namespace wetmix::io::h5
