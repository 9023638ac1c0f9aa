#pragma once
// A thin, checked layer over the HDF5 C API for the output package: every call's status is checked, and a
// failure becomes a RunError naming the file, the object and HDF5's own reason. Serial access only (rank 0
// writes what was gathered to it), with the default file access properties apart from the close degree.
#include <hdf5.h>

#include <string>
#include <vector>

namespace fracas::hdf5 {

struct Shape {
  hsize_t rows = 0, cols = 0;
};

// A group, dataset or file root: owns its HDF5 id and remembers where it lives, for error messages.
class Object {
 public:
  Object(hid_t id, std::string file, std::string path);
  Object(Object&& other) noexcept;
  Object& operator=(Object&& other) noexcept;
  Object(const Object&) = delete;
  Object& operator=(const Object&) = delete;
  ~Object();

  hid_t id() const { return id_; }
  void close();  // checked; the destructor closes unchecked
  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }

  // Children of a group.
  bool contains(const std::string& name) const;
  bool childIsGroup(const std::string& name) const;
  std::vector<std::string> childNames() const;  // in name order
  Object createGroup(const std::string& name) const;
  Object openGroup(const std::string& name) const;
  Object openDataset(const std::string& name) const;
  void unlink(const std::string& name) const;
  // Gives `target` (an object of the same file) a second name, `name` in this group: one object, two paths.
  void link(const Object& target, const std::string& name) const;

  // 2-D datasets, row-major; stored in the native types so that a read returns the very bits written.
  Object writeMatrix(const std::string& name, const std::vector<double>& values, hsize_t rows, hsize_t cols) const;
  Object writeMatrix(const std::string& name, const std::vector<long long>& values, hsize_t rows,
                     hsize_t cols) const;
  // Of this dataset: its shape (it must be 2-D) and its values.
  Shape shape() const;
  std::vector<double> readDoubles() const;

  // Attributes of this object.
  bool hasAttribute(const std::string& name) const;
  void setAttribute(const std::string& name, double value) const;
  void setAttribute(const std::string& name, long long value) const;
  void setAttribute(const std::string& name, const std::string& value) const;
  void setAttribute(const std::string& name, const std::vector<std::string>& values) const;
  double doubleAttribute(const std::string& name) const;
  long long int64Attribute(const std::string& name) const;
  std::string stringAttribute(const std::string& name) const;
  std::vector<std::string> stringListAttribute(const std::string& name) const;

  // Throws RunError: "HDF5 could not <action> <path> in <file>: <HDF5's reason>".
  [[noreturn]] void fail(const std::string& action, const std::string& what) const;

 private:
  std::string childPath(const std::string& name) const;
  std::vector<std::string> readStrings(const std::string& name) const;

  hid_t id_ = -1;
  std::string file_, path_;
};

// Turns HDF5's automatic printing of its error stack off while alive (we report errors ourselves), and back on.
class QuietErrors {
 public:
  QuietErrors();
  ~QuietErrors();
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;

 private:
  H5E_auto2_t oldFunction_ = nullptr;
  void* oldData_ = nullptr;
};

// An open file. close() reports a failure to write it out; the destructor closes without reporting.
class File {
 public:
  enum class Mode { Create, ReadOnly, ReadWrite };  // Create replaces an existing file
  File(const std::string& path, Mode mode);
  File(const File&) = delete;
  File& operator=(const File&) = delete;
  const Object& root() const { return root_; }
  void close() { root_.close(); }

 private:
  QuietErrors quiet_;  // declared first: errors stay quiet until the file is closed
  Object root_;
};

}  // namespace fracas::hdf5
