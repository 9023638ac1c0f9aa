#include "fracas/output/Hdf5Io.hpp"
#include "fracas/output/Hdf5Status.hpp"

#include "fracas/Errors.hpp"

#include <utility>

namespace fracas::hdf5 {
namespace {

// The deepest entry of HDF5's error stack says what actually went wrong (e.g. "errno = 2 ... No such file").
herr_t keepDeepestMessage(unsigned, const H5E_error2_t* error, void* data) {
  if (error->desc && *error->desc) *static_cast<std::string*>(data) = error->desc;
  return 0;
}

std::string hdf5Reason() {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, keepDeepestMessage, &reason);
  // A failed system call comes as "file write failed: time = ..., errno = 28, error message = 'No space left on
  // device', buf = ...": the system's message is what a user needs.
  const std::string marker = "error message = '";
  if (const auto start = reason.find(marker); start != std::string::npos) {
    const auto end = reason.find('\'', start + marker.size());
    const std::string what = reason.substr(0, reason.find(':'));
    reason = what + ": " + reason.substr(start + marker.size(), end - start - marker.size());
  }
  return reason.empty() ? "no reason given" : reason;
}

// Temporary ids (dataspaces, types, attributes, property lists), closed on scope exit.
class Temp {
 public:
  Temp(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Temp(const Temp&) = delete;
  Temp& operator=(const Temp&) = delete;
  ~Temp() {
    if (id_ >= 0) close_(id_);
  }
  operator hid_t() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

Temp variableStringType() {
  hid_t type = H5Tcopy(H5T_C_S1);
  if (type >= 0 && (H5Tset_size(type, H5T_VARIABLE) < 0 || H5Tset_cset(type, H5T_CSET_UTF8) < 0)) {
    H5Tclose(type);
    type = -1;
  }
  return Temp(type, H5Tclose);
}

}  // namespace

Object::Object(hid_t id, std::string file, std::string path)
    : id_(id), file_(std::move(file)), path_(std::move(path)) {}

Object::Object(Object&& other) noexcept
    : id_(std::exchange(other.id_, -1)), file_(std::move(other.file_)), path_(std::move(other.path_)) {}

Object& Object::operator=(Object&& other) noexcept {
  if (this != &other) {
    if (id_ >= 0) H5Idec_ref(id_);
    id_ = std::exchange(other.id_, -1);
    file_ = std::move(other.file_);
    path_ = std::move(other.path_);
  }
  return *this;
}

Object::~Object() {
  if (id_ >= 0) H5Idec_ref(id_);  // closes any kind of object when the last reference goes
}

void Object::close() {
  if (id_ < 0) return;
  const herr_t status = H5Iget_type(id_) == H5I_FILE ? H5Fclose(id_) : H5Oclose(id_);
  id_ = -1;
  if (status < 0) fail("close", path_);
}

void Object::fail(const std::string& action, const std::string& what) const {
  throw RunError("HDF5 could not " + action + " " + what + " in " + file_ + ": " + hdf5Reason());
}

std::string Object::childPath(const std::string& name) const {
  return path_ == "/" ? "/" + name : path_ + "/" + name;
}

bool Object::contains(const std::string& name) const {
  const htri_t exists = H5Lexists(id_, name.c_str(), H5P_DEFAULT);
  if (exists < 0) fail("look for", childPath(name));
  return exists > 0;
}

bool Object::childIsGroup(const std::string& name) const {
  Temp child(H5Oopen(id_, name.c_str(), H5P_DEFAULT), H5Oclose);
  if (!child.ok()) fail("open", childPath(name));
  return H5Iget_type(child) == H5I_GROUP;
}

namespace {
herr_t collectName(hid_t, const char* name, const H5L_info_t*, void* data) {
  static_cast<std::vector<std::string>*>(data)->emplace_back(name);
  return 0;
}
}  // namespace

std::vector<std::string> Object::childNames() const {
  std::vector<std::string> names;
  hsize_t position = 0;
  if (H5Literate(id_, H5_INDEX_NAME, H5_ITER_INC, &position, collectName, &names) < 0)
    fail("list the members of", path_);
  return names;
}

Object Object::createGroup(const std::string& name) const {
  const hid_t group = H5Gcreate2(id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (group < 0) fail("create group", childPath(name));
  return Object(group, file_, childPath(name));
}

Object Object::openGroup(const std::string& name) const {
  const hid_t group = H5Gopen2(id_, name.c_str(), H5P_DEFAULT);
  if (group < 0) fail("open group", childPath(name));
  return Object(group, file_, childPath(name));
}

Object Object::openDataset(const std::string& name) const {
  const hid_t dataset = H5Dopen2(id_, name.c_str(), H5P_DEFAULT);
  if (dataset < 0) fail("open dataset", childPath(name));
  return Object(dataset, file_, childPath(name));
}

void Object::unlink(const std::string& name) const {
  if (H5Ldelete(id_, name.c_str(), H5P_DEFAULT) < 0) fail("delete", childPath(name));
}

void Object::link(const Object& target, const std::string& name) const {
  if (H5Lcreate_hard(target.id(), ".", id_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT) < 0)
    fail("link " + target.path() + " as", childPath(name));
}

namespace {
Object writeMatrixOfType(const Object& parent, const std::string& name, hid_t type, const void* values,
                         hsize_t rows, hsize_t cols) {
  const hsize_t dims[2] = {rows, cols};
  const std::string path = parent.path() == "/" ? "/" + name : parent.path() + "/" + name;
  Temp space(H5Screate_simple(2, dims, nullptr), H5Sclose);
  if (!space.ok()) parent.fail("describe the shape of", path);
  // The native type as file type: no conversion on write or read, so the bits survive unchanged.
  const hid_t dataset = H5Dcreate2(parent.id(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (dataset < 0) parent.fail("create dataset", path);
  Object result(dataset, parent.file(), path);
  if (rows * cols > 0 && H5Dwrite(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values) < 0)
    parent.fail("write dataset", path);
  return result;
}
}  // namespace

Object Object::writeMatrix(const std::string& name, const std::vector<double>& values, hsize_t rows,
                           hsize_t cols) const {
  if (values.size() != rows * cols) throw std::logic_error("writeMatrix: " + name + " has the wrong size");
  return writeMatrixOfType(*this, name, H5T_NATIVE_DOUBLE, values.data(), rows, cols);
}

Object Object::writeMatrix(const std::string& name, const std::vector<long long>& values, hsize_t rows,
                           hsize_t cols) const {
  if (values.size() != rows * cols) throw std::logic_error("writeMatrix: " + name + " has the wrong size");
  return writeMatrixOfType(*this, name, H5T_NATIVE_LLONG, values.data(), rows, cols);
}

Shape Object::shape() const {
  Temp space(H5Dget_space(id_), H5Sclose);
  if (!space.ok()) fail("read the shape of", path_);
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) fail("read the shape of", path_);
  if (rank != 2) throw RunError(path_ + " in " + file_ + " is not a 2-D dataset");
  hsize_t dims[2] = {0, 0};
  if (H5Sget_simple_extent_dims(space, dims, nullptr) < 0) fail("read the shape of", path_);
  return {dims[0], dims[1]};
}

std::vector<double> Object::readDoubles() const {
  const Shape s = shape();
  std::vector<double> values(s.rows * s.cols);
  if (!values.empty() && H5Dread(id_, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0)
    fail("read dataset", path_);
  return values;
}

bool Object::hasAttribute(const std::string& name) const {
  const htri_t exists = H5Aexists(id_, name.c_str());
  if (exists < 0) fail("look for attribute '" + name + "' of", path_);
  return exists > 0;
}

namespace {
void writeAttribute(const Object& owner, const std::string& name, hid_t type, hid_t space, const void* value) {
  if (owner.hasAttribute(name) && H5Adelete(owner.id(), name.c_str()) < 0)
    owner.fail("replace attribute '" + name + "' of", owner.path());
  Temp attribute(H5Acreate2(owner.id(), name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  if (!attribute.ok() || H5Awrite(attribute, type, value) < 0)
    owner.fail("write attribute '" + name + "' of", owner.path());
}

void readScalarAttribute(const Object& owner, const std::string& name, hid_t memoryType, void* value) {
  Temp attribute(H5Aopen(owner.id(), name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attribute.ok()) owner.fail("open attribute '" + name + "' of", owner.path());
  Temp space(H5Aget_space(attribute), H5Sclose);
  if (!space.ok() || H5Sget_simple_extent_npoints(space) != 1)
    throw RunError("attribute '" + name + "' of " + owner.path() + " in " + owner.file() + " is not a single value");
  if (H5Aread(attribute, memoryType, value) < 0) owner.fail("read attribute '" + name + "' of", owner.path());
}
}  // namespace

void Object::setAttribute(const std::string& name, double value) const {
  Temp space(H5Screate(H5S_SCALAR), H5Sclose);
  writeAttribute(*this, name, H5T_NATIVE_DOUBLE, space, &value);
}

void Object::setAttribute(const std::string& name, long long value) const {
  Temp space(H5Screate(H5S_SCALAR), H5Sclose);
  writeAttribute(*this, name, H5T_NATIVE_LLONG, space, &value);
}

void Object::setAttribute(const std::string& name, const std::string& value) const {
  Temp space(H5Screate(H5S_SCALAR), H5Sclose);
  Temp type = variableStringType();
  if (!type.ok()) fail("make a string type for attribute '" + name + "' of", path_);
  const char* text = value.c_str();
  writeAttribute(*this, name, type, space, &text);
}

void Object::setAttribute(const std::string& name, const std::vector<std::string>& values) const {
  const hsize_t count = values.size();
  Temp space(H5Screate_simple(1, &count, nullptr), H5Sclose);
  Temp type = variableStringType();
  if (!type.ok()) fail("make a string type for attribute '" + name + "' of", path_);
  std::vector<const char*> texts;
  for (const auto& v : values) texts.push_back(v.c_str());
  const char* none = nullptr;  // HDF5 wants a buffer even for an empty list
  writeAttribute(*this, name, type, space, texts.empty() ? &none : texts.data());
}

double Object::doubleAttribute(const std::string& name) const {
  double value = 0;
  readScalarAttribute(*this, name, H5T_NATIVE_DOUBLE, &value);
  return value;
}

long long Object::int64Attribute(const std::string& name) const {
  long long value = 0;
  readScalarAttribute(*this, name, H5T_NATIVE_LLONG, &value);
  return value;
}

std::vector<std::string> Object::readStrings(const std::string& name) const {
  const std::string what = "attribute '" + name + "' of";
  Temp attribute(H5Aopen(id_, name.c_str(), H5P_DEFAULT), H5Aclose);
  if (!attribute.ok()) fail("open " + what, path_);
  Temp fileType(H5Aget_type(attribute), H5Tclose);
  Temp space(H5Aget_space(attribute), H5Sclose);
  if (!fileType.ok() || !space.ok()) fail("inspect " + what, path_);
  if (H5Tget_class(fileType) != H5T_STRING)
    throw RunError("attribute '" + name + "' of " + path_ + " in " + file_ + " is not text");
  const hssize_t count = H5Sget_simple_extent_npoints(space);
  if (count < 0) fail("inspect " + what, path_);
  std::vector<std::string> result;
  if (count == 0) return result;
  if (H5Tis_variable_str(fileType) > 0) {
    Temp memoryType = variableStringType();
    std::vector<char*> texts(static_cast<size_t>(count), nullptr);
    if (!memoryType.ok() || H5Aread(attribute, memoryType, texts.data()) < 0) fail("read " + what, path_);
    for (char* t : texts) result.emplace_back(t ? t : "");
    H5Dvlen_reclaim(memoryType, space, H5P_DEFAULT, texts.data());
  } else {  // fixed-length strings, as other tools may write them
    const size_t size = H5Tget_size(fileType);
    Temp memoryType(H5Tcopy(fileType), H5Tclose);
    std::vector<char> buffer(size * static_cast<size_t>(count));
    if (!memoryType.ok() || H5Aread(attribute, memoryType, buffer.data()) < 0) fail("read " + what, path_);
    for (hssize_t i = 0; i < count; ++i) {
      std::string text(buffer.data() + i * size, size);
      result.push_back(text.substr(0, text.find('\0')));
    }
  }
  return result;
}

std::string Object::stringAttribute(const std::string& name) const {
  auto texts = readStrings(name);
  if (texts.size() != 1)
    throw RunError("attribute '" + name + "' of " + path_ + " in " + file_ + " is not a single text");
  return texts.front();
}

std::vector<std::string> Object::stringListAttribute(const std::string& name) const { return readStrings(name); }

long long openObjectCount() { return H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL); }

QuietErrors::QuietErrors() {
  H5Eget_auto2(H5E_DEFAULT, &oldFunction_, &oldData_);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
}

QuietErrors::~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, oldFunction_, oldData_); }

namespace {
hid_t openOrCreate(const std::string& path, File::Mode mode) {
  // Closing a file with objects still open is a bug in this package: make H5Fclose say so instead of deferring.
  Temp access(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  if (!access.ok() || H5Pset_fclose_degree(access, H5F_CLOSE_SEMI) < 0)
    throw RunError("HDF5 could not set up file access for " + path + ": " + hdf5Reason());
#if H5_VERSION_GE(1, 10, 7)
  // Someone looking at fields.h5 during the run (ParaView, h5py) holds a lock on it that would make the next
  // snapshot, and so the run, fail; some parallel file systems have no locks at all. We are the only writer,
  // so HDF5's file locks protect nothing here.
  if (H5Pset_file_locking(access, false, true) < 0)
    throw RunError("HDF5 could not set up file access for " + path + ": " + hdf5Reason());
#endif
  hid_t id = -1;
  if (mode == File::Mode::Create)
    id = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  else
    id = H5Fopen(path.c_str(), mode == File::Mode::ReadWrite ? H5F_ACC_RDWR : H5F_ACC_RDONLY, access);
  if (id < 0)
    throw RunError("HDF5 could not " + std::string(mode == File::Mode::Create ? "create " : "open ") + path +
                   ": " + hdf5Reason());
  return id;
}
}  // namespace

File::File(const std::string& path, Mode mode) : quiet_(), root_(openOrCreate(path, mode), path, "/") {}

}  // namespace fracas::hdf5
