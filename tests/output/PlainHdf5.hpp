#pragma once
// Reading back what the output package wrote, with the plain HDF5 C API and nothing of the package itself,
// so that the tests check the files against an independent reader. Failures throw std::runtime_error.
#include <hdf5.h>

#include <string>
#include <vector>

namespace fracas::test {

struct DoubleMatrix {
  std::vector<hsize_t> dims;
  std::vector<double> values;
};

bool hasObject(const std::string& file, const std::string& path);
bool isDataset(const std::string& file, const std::string& path);
std::vector<std::string> groupMembers(const std::string& file, const std::string& path);
DoubleMatrix readDoubles(const std::string& file, const std::string& path);
std::vector<long long> readInt64s(const std::string& file, const std::string& path, std::vector<hsize_t>& dims);
double readDoubleAttribute(const std::string& file, const std::string& path, const std::string& name);
long long readInt64Attribute(const std::string& file, const std::string& path, const std::string& name);
// Variable-length string attributes: one string, or a 1-D list.
std::vector<std::string> readStringAttribute(const std::string& file, const std::string& path,
                                             const std::string& name);

}  // namespace fracas::test
