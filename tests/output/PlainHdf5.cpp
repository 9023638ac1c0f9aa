#include "PlainHdf5.hpp"

#include <stdexcept>

namespace fracas::test {
namespace {

class OpenFile {
 public:
  explicit OpenFile(const std::string& file) : id(H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)) {
    if (id < 0) throw std::runtime_error("cannot open " + file);
  }
  ~OpenFile() { H5Fclose(id); }
  hid_t id;
};

void require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(what);
}

herr_t collect(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->emplace_back(name);
  return 0;
}

template <class T>
std::vector<T> readAll(const std::string& file, const std::string& path, hid_t type, std::vector<hsize_t>& dims) {
  OpenFile f(file);
  hid_t dataset = H5Dopen2(f.id, path.c_str(), H5P_DEFAULT);
  require(dataset >= 0, "no dataset " + path);
  hid_t space = H5Dget_space(dataset);
  dims.assign(H5Sget_simple_extent_ndims(space), 0);
  H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  std::vector<T> values(H5Sget_simple_extent_npoints(space));
  const herr_t status = values.empty() ? 0 : H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Sclose(space);
  H5Dclose(dataset);
  require(status >= 0, "cannot read " + path);
  return values;
}

template <class T>
T readAttribute(const std::string& file, const std::string& path, const std::string& name, hid_t type) {
  OpenFile f(file);
  hid_t attribute = H5Aopen_by_name(f.id, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  require(attribute >= 0, "no attribute " + name + " on " + path);
  T value{};
  const herr_t status = H5Aread(attribute, type, &value);
  H5Aclose(attribute);
  require(status >= 0, "cannot read attribute " + name + " on " + path);
  return value;
}

}  // namespace

bool hasObject(const std::string& file, const std::string& path) {
  OpenFile f(file);
  H5E_auto2_t function;
  void* data;
  H5Eget_auto2(H5E_DEFAULT, &function, &data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const hid_t object = H5Oopen(f.id, path.c_str(), H5P_DEFAULT);
  H5Eset_auto2(H5E_DEFAULT, function, data);
  if (object < 0) return false;
  H5Oclose(object);
  return true;
}

bool isDataset(const std::string& file, const std::string& path) {
  if (!hasObject(file, path)) return false;
  OpenFile f(file);
  const hid_t object = H5Oopen(f.id, path.c_str(), H5P_DEFAULT);
  const bool dataset = H5Iget_type(object) == H5I_DATASET;
  H5Oclose(object);
  return dataset;
}

std::vector<std::string> groupMembers(const std::string& file, const std::string& path) {
  OpenFile f(file);
  hid_t group = H5Gopen2(f.id, path.c_str(), H5P_DEFAULT);
  require(group >= 0, "no group " + path);
  std::vector<std::string> names;
  H5Literate(group, H5_INDEX_NAME, H5_ITER_INC, nullptr, collect, &names);
  H5Gclose(group);
  return names;
}

DoubleMatrix readDoubles(const std::string& file, const std::string& path) {
  DoubleMatrix m;
  m.values = readAll<double>(file, path, H5T_NATIVE_DOUBLE, m.dims);
  return m;
}

std::vector<long long> readInt64s(const std::string& file, const std::string& path, std::vector<hsize_t>& dims) {
  return readAll<long long>(file, path, H5T_NATIVE_LLONG, dims);
}

double readDoubleAttribute(const std::string& file, const std::string& path, const std::string& name) {
  return readAttribute<double>(file, path, name, H5T_NATIVE_DOUBLE);
}

long long readInt64Attribute(const std::string& file, const std::string& path, const std::string& name) {
  return readAttribute<long long>(file, path, name, H5T_NATIVE_LLONG);
}

std::vector<std::string> readStringAttribute(const std::string& file, const std::string& path,
                                             const std::string& name) {
  OpenFile f(file);
  hid_t attribute = H5Aopen_by_name(f.id, path.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT);
  require(attribute >= 0, "no attribute " + name + " on " + path);
  hid_t space = H5Aget_space(attribute);
  std::vector<char*> texts(H5Sget_simple_extent_npoints(space), nullptr);
  hid_t fileType = H5Aget_type(attribute);
  require(H5Tis_variable_str(fileType) > 0, "attribute " + name + " on " + path + " is not variable-length text");
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, H5T_VARIABLE);
  H5Tset_cset(type, H5Tget_cset(fileType));
  H5Tclose(fileType);
  const herr_t status = H5Aread(attribute, type, texts.data());
  std::vector<std::string> result;
  for (char* t : texts) result.emplace_back(t ? t : "");
  if (status >= 0) H5Dvlen_reclaim(type, space, H5P_DEFAULT, texts.data());
  H5Tclose(type);
  H5Sclose(space);
  H5Aclose(attribute);
  require(status >= 0, "cannot read attribute " + name + " on " + path);
  return result;
}

}  // namespace fracas::test
