#include "fracas/output/SeriesFile.hpp"

#include "fracas/Errors.hpp"

#include <hdf5.h>

#include <filesystem>

namespace fracas {

namespace {

void check(herr_t status, const std::string& what, const std::string& file) {
  if (status < 0) throw RunError("HDF5 failed to " + what + " in " + file);
}

hid_t checkId(hid_t id, const std::string& what, const std::string& file) {
  if (id < 0) throw RunError("HDF5 failed to " + what + " in " + file);
  return id;
}

hid_t openFile(const std::string& file) {
  const hid_t access = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_file_locking(access, false, true);  // a reader (ParaView, h5py) must not stop the run
  const hid_t id = std::filesystem::exists(file) ? H5Fopen(file.c_str(), H5F_ACC_RDWR, access)
                                                 : H5Fcreate(file.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, access);
  H5Pclose(access);
  return checkId(id, "open the file", file);
}

void writeStringAttribute(hid_t object, const std::string& name, const std::string& value, const std::string& file) {
  if (H5Aexists(object, name.c_str()) > 0) H5Adelete(object, name.c_str());
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.empty() ? 1 : value.size());
  const hid_t scalar = H5Screate(H5S_SCALAR);
  const hid_t attribute = H5Acreate2(object, name.c_str(), type, scalar, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t written = attribute >= 0 ? H5Awrite(attribute, type, value.c_str()) : -1;
  if (attribute >= 0) H5Aclose(attribute);
  H5Sclose(scalar);
  H5Tclose(type);
  check(written, "write the attribute " + name, file);
}

}  // namespace

SeriesGroup::SeriesGroup(const std::string& file, const std::string& name, bool fresh) : file_(file) {
  fileId_ = openFile(file);
  const bool exists = H5Lexists(fileId_, name.c_str(), H5P_DEFAULT) > 0;
  if (fresh && exists) H5Ldelete(fileId_, name.c_str(), H5P_DEFAULT);
  if (!fresh && !exists) {
    H5Fclose(fileId_);
    throw RunError("cannot continue the series '" + name + "' in " + file + ": it is not there");
  }
  group_ = fresh ? H5Gcreate2(fileId_, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)
                 : H5Gopen2(fileId_, name.c_str(), H5P_DEFAULT);
  if (group_ < 0) {
    H5Fclose(fileId_);
    throw RunError("HDF5 failed to open the group '" + name + "' in " + file);
  }
}

bool SeriesGroup::exists(const std::string& file, const std::string& name) {
  if (!std::filesystem::exists(file)) return false;
  const hid_t id = openFile(file);
  const bool found = H5Lexists(id, name.c_str(), H5P_DEFAULT) > 0;
  H5Fclose(id);
  return found;
}

SeriesGroup::~SeriesGroup() {
  if (group_ >= 0) H5Gclose(group_);
  if (fileId_ >= 0) H5Fclose(fileId_);
}

void SeriesGroup::createSeries(const std::string& dataset, size_t columns, const std::string& unit) {
  const int rank = columns > 0 ? 2 : 1;
  hsize_t dims[2] = {0, columns}, maxDims[2] = {H5S_UNLIMITED, columns};
  hsize_t chunk[2] = {rank == 1 ? hsize_t{256} : hsize_t{16}, columns > 0 ? columns : 1};
  const hid_t space = checkId(H5Screate_simple(rank, dims, maxDims), "create a dataspace", file_);
  const hid_t properties = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(properties, rank, chunk);
  const hid_t set = checkId(
      H5Dcreate2(group_, dataset.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, properties, H5P_DEFAULT),
      "create " + dataset, file_);
  writeStringAttribute(set, "unit", unit, file_);
  H5Dclose(set);
  H5Pclose(properties);
  H5Sclose(space);
}

void SeriesGroup::appendRow(const std::string& dataset, const double* values, size_t columns) {
  const hid_t set = checkId(H5Dopen2(group_, dataset.c_str(), H5P_DEFAULT), "open " + dataset, file_);
  hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 0};
  const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
  H5Sclose(space);
  hsize_t grown[2] = {dims[0] + 1, columns};
  check(H5Dset_extent(set, grown), "extend " + dataset, file_);
  space = H5Dget_space(set);
  hsize_t start[2] = {dims[0], 0}, count[2] = {1, columns};
  H5Sselect_hyperslab(space, H5S_SELECT_SET, start, nullptr, count, nullptr);
  const hid_t memory = H5Screate_simple(rank, count, nullptr);
  check(H5Dwrite(set, H5T_NATIVE_DOUBLE, memory, space, H5P_DEFAULT, values), "write " + dataset, file_);
  H5Sclose(memory);
  H5Sclose(space);
  H5Dclose(set);
}

void SeriesGroup::truncateRows(const std::string& dataset, size_t rows, size_t columns) {
  const hid_t set = checkId(H5Dopen2(group_, dataset.c_str(), H5P_DEFAULT), "open " + dataset, file_);
  hsize_t dims[2] = {rows, columns};
  check(H5Dset_extent(set, dims), "truncate " + dataset, file_);
  H5Dclose(set);
}

std::vector<double> SeriesGroup::read(const std::string& dataset) const {
  const hid_t set = checkId(H5Dopen2(group_, dataset.c_str(), H5P_DEFAULT), "open " + dataset, file_);
  const hid_t space = H5Dget_space(set);
  const hssize_t n = H5Sget_simple_extent_npoints(space);
  std::vector<double> values(n > 0 ? static_cast<size_t>(n) : 0);
  if (!values.empty())
    check(H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "read " + dataset, file_);
  H5Sclose(space);
  H5Dclose(set);
  return values;
}

void SeriesGroup::writeFixed(const std::string& dataset, const std::vector<double>& values, size_t rows,
                             size_t columns, const std::string& unit) {
  if (H5Lexists(group_, dataset.c_str(), H5P_DEFAULT) > 0) H5Ldelete(group_, dataset.c_str(), H5P_DEFAULT);
  const int rank = columns > 0 ? 2 : 1;
  hsize_t dims[2] = {rows, columns};
  const hid_t space = H5Screate_simple(rank, dims, nullptr);
  const hid_t set = checkId(
      H5Dcreate2(group_, dataset.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
      "create " + dataset, file_);
  if (!values.empty())
    check(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()), "write " + dataset, file_);
  writeStringAttribute(set, "unit", unit, file_);
  H5Dclose(set);
  H5Sclose(space);
}

void SeriesGroup::setAttribute(const std::string& name, double value) { setAttribute(name, std::vector<double>{value}); }

void SeriesGroup::setAttribute(const std::string& name, const std::vector<double>& values) {
  if (H5Aexists(group_, name.c_str()) > 0) H5Adelete(group_, name.c_str());
  hsize_t n = values.size();
  const hid_t space = values.size() == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr);
  const hid_t attribute = checkId(H5Acreate2(group_, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT),
                                  "write the attribute " + name, file_);
  check(H5Awrite(attribute, H5T_NATIVE_DOUBLE, values.data()), "write the attribute " + name, file_);
  H5Aclose(attribute);
  H5Sclose(space);
}

void SeriesGroup::setAttribute(const std::string& name, const std::string& value) {
  writeStringAttribute(group_, name, value, file_);
}

}  // namespace fracas
