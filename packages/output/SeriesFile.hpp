#pragma once
// Time series in an HDF5 file that grow by one row per record (fault series, stations): one group per series
// owner, datasets of fixed columns and unlimited rows, each with a "unit" attribute. Rank 0 only. The file is
// opened for each call and closed again, so a reader (ParaView, h5py) may look at it while the run goes on.
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace fracas {

class SeriesGroup {
 public:
  // Opens `file` (created if missing) and its group `name`. fresh: the group is created anew (an old one of that
  // name is removed); otherwise it must exist.
  SeriesGroup(const std::string& file, const std::string& name, bool fresh);
  ~SeriesGroup();
  // True when `file` exists and holds the group `name`.
  static bool exists(const std::string& file, const std::string& name);
  SeriesGroup(const SeriesGroup&) = delete;
  SeriesGroup& operator=(const SeriesGroup&) = delete;

  // A growing dataset of `columns` columns (0: one value per row, a 1-D dataset).
  void createSeries(const std::string& dataset, size_t columns, const std::string& unit);
  void appendRow(const std::string& dataset, const double* values, size_t columns);
  void truncateRows(const std::string& dataset, size_t rows, size_t columns);
  std::vector<double> read(const std::string& dataset) const;  // all of it, row-major
  // A fixed dataset, replaced if present.
  void writeFixed(const std::string& dataset, const std::vector<double>& values, size_t rows, size_t columns,
                  const std::string& unit);
  void setAttribute(const std::string& name, double value);
  void setAttribute(const std::string& name, const std::string& value);
  void setAttribute(const std::string& name, const std::vector<double>& values);

 private:
  std::string file_;
  std::int64_t fileId_ = -1, group_ = -1;  // HDF5 ids (hid_t), kept out of this header
};

// When a series kept in memory is written: every 64 records, or when its oldest waiting record is 10 s (wall
// clock) old, so that opening the file costs little against the steps and a reader still sees a running series.
class SeriesFlushPolicy {
 public:
  bool due(size_t waiting) const {
    return waiting >= 64 || (waiting > 0 && std::chrono::steady_clock::now() - oldest_ > std::chrono::seconds(10));
  }
  void recorded(size_t waiting) {
    if (waiting == 1) oldest_ = std::chrono::steady_clock::now();
  }

 private:
  std::chrono::steady_clock::time_point oldest_;
};

}  // namespace fracas
