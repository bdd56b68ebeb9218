// The HDF5 writer (C API of Debian's libhdf5-dev): contiguous datasets of
// the full shape, created with the file, filled by hyperslabs of buffered
// rows.
#include "trajectory/hdf5_writer.h"

#include <fcntl.h>
#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "model/input_error.h"

namespace dpmsr {

namespace {

// An HDF5 identifier, closed by its close function when it goes.
class Id {
 public:
  Id() = default;
  Id(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Id(Id&& other) noexcept : id_(other.id_), close_(other.close_) { other.id_ = -1; }
  Id& operator=(Id&& other) noexcept {
    std::swap(id_, other.id_);
    std::swap(close_, other.close_);
    return *this;
  }
  ~Id() {
    if (id_ >= 0) close_(id_);
  }
  hid_t get() const { return id_; }
  // Closes now, returning HDF5's status.
  herr_t Close() {
    const herr_t status = id_ >= 0 ? close_(id_) : 0;
    id_ = -1;
    return status;
  }

 private:
  hid_t id_ = -1;
  herr_t (*close_)(hid_t) = nullptr;
};

class Hdf5File final : public Hdf5TrajectoryWriter {
 public:
  Hdf5File(const std::string& path, const TrajectorySelection& selection);
  void WriteAttributes(const Hdf5Attributes& attributes) override;
  void WriteStep(std::span<const double> x, std::span<const double> v) override;
  void Finish() override;

 private:
  // Throws std::runtime_error naming the file and what failed when HDF5
  // returned a negative status or identifier.
  template <typename Status>
  Status Check(Status status, const char* what) const {
    if (status < 0) throw std::runtime_error(fmt::format("{}: HDF5: {} failed", path_, what));
    return status;
  }
  Id Dataset(const char* name, hid_t file_type, const std::vector<hsize_t>& shape);
  void StringAttribute(const char* name, const std::string& value);
  // Writes the buffered rows after the rows already written.
  void WriteGroup();

  std::string path_;
  hsize_t rows_, columns_, group_rows_;
  hsize_t written_ = 0, buffered_ = 0;
  std::vector<double> x_buffer_, v_buffer_;
  // Declared before the datasets, so closed after them.
  Id file_;
  Id x_, v_;
};

Hdf5File::Hdf5File(const std::string& path, const TrajectorySelection& selection)
    : path_(path),
      rows_(static_cast<hsize_t>(selection.NumWrittenSteps())),
      columns_(selection.agents.size()),
      group_rows_(std::clamp<hsize_t>(
          kGroupBytes / (sizeof(double) * std::max<hsize_t>(columns_, 1)), 1, rows_)) {
  file_ = Id(Check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "creating"),
             H5Fclose);
  x_ = Dataset("x", H5T_IEEE_F64LE, {rows_, columns_});
  v_ = Dataset("v", H5T_IEEE_F64LE, {rows_, columns_});

  const std::vector<int64_t> steps = selection.WrittenSteps();
  Id k = Dataset("k", H5T_STD_I64LE, {rows_});
  Check(H5Dwrite(k.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps.data()),
        "writing k");
  std::vector<int32_t> numbers(selection.agents.begin(), selection.agents.end());
  for (int32_t& a : numbers) ++a;
  Id agent = Dataset("agent", H5T_STD_I32LE, {columns_});
  Check(H5Dwrite(agent.get(), H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, numbers.data()),
        "writing agent");
  x_buffer_.resize(group_rows_ * columns_);
  v_buffer_.resize(group_rows_ * columns_);
}

Id Hdf5File::Dataset(const char* name, hid_t file_type, const std::vector<hsize_t>& shape) {
  Id space(
      Check(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), nullptr), "a dataspace"),
      H5Sclose);
  Id properties(Check(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"), H5Pclose);
  // Every element is written, so no fill values are written first.
  Check(H5Pset_fill_time(properties.get(), H5D_FILL_TIME_NEVER), "dataset properties");
  return Id(Check(H5Dcreate2(file_.get(), name, file_type, space.get(), H5P_DEFAULT,
                             properties.get(), H5P_DEFAULT),
                  name),
            H5Dclose);
}

void Hdf5File::WriteAttributes(const Hdf5Attributes& attributes) {
  StringAttribute("scenario", attributes.scenario);
  StringAttribute("engine", attributes.engine);
  StringAttribute("values", attributes.values);
}

// A variable-length UTF-8 string: its text lives in the file's heap, so
// a scenario of any size fits (a fixed-size attribute is limited to 64 KB).
void Hdf5File::StringAttribute(const char* name, const std::string& value) {
  Id type(Check(H5Tcopy(H5T_C_S1), "a string type"), H5Tclose);
  Check(H5Tset_size(type.get(), H5T_VARIABLE), "a string type");
  Check(H5Tset_cset(type.get(), H5T_CSET_UTF8), "a string type");
  Id space(Check(H5Screate(H5S_SCALAR), "a dataspace"), H5Sclose);
  Id attribute(
      Check(H5Acreate2(file_.get(), name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT), name),
      H5Aclose);
  const char* text = value.c_str();
  Check(H5Awrite(attribute.get(), type.get(), &text), name);
}

void Hdf5File::WriteStep(std::span<const double> x, std::span<const double> v) {
  if (x.size() != columns_ || v.size() != columns_) {
    throw std::invalid_argument(fmt::format("{}: a step of {} and {} values for {} agents", path_,
                                            x.size(), v.size(), columns_));
  }
  if (written_ + buffered_ == rows_) {
    throw std::invalid_argument(fmt::format("{}: more than {} steps", path_, rows_));
  }
  std::copy(x.begin(), x.end(), x_buffer_.begin() + buffered_ * columns_);
  std::copy(v.begin(), v.end(), v_buffer_.begin() + buffered_ * columns_);
  if (++buffered_ == group_rows_) WriteGroup();
}

void Hdf5File::WriteGroup() {
  const hsize_t start[2] = {written_, 0};
  const hsize_t count[2] = {buffered_, columns_};
  Id memory(Check(H5Screate_simple(2, count, nullptr), "a dataspace"), H5Sclose);
  for (const auto& [dataset, buffer] : {std::pair{&x_, &x_buffer_}, std::pair{&v_, &v_buffer_}}) {
    Id rows(Check(H5Dget_space(dataset->get()), "a dataspace"), H5Sclose);
    Check(H5Sselect_hyperslab(rows.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
          "selecting rows");
    Check(H5Dwrite(dataset->get(), H5T_NATIVE_DOUBLE, memory.get(), rows.get(), H5P_DEFAULT,
                   buffer->data()),
          "writing rows");
  }
  written_ += buffered_;
  buffered_ = 0;
}

void Hdf5File::Finish() {
  if (buffered_ > 0) WriteGroup();
  if (written_ != rows_) {
    throw std::logic_error(
        fmt::format("{}: {} of {} steps written before Finish", path_, written_, rows_));
  }
  Check(x_.Close(), "closing x");
  Check(v_.Close(), "closing v");
  Check(file_.Close(), "closing the file");
}

}  // namespace

bool Hdf5Available() { return true; }

std::unique_ptr<Hdf5TrajectoryWriter> OpenHdf5Trajectory(const std::string& path,
                                                         const std::string& option,
                                                         const TrajectorySelection& selection) {
  if (path == "-") {
    throw InputError(option, "HDF5 needs a file, not standard output");
  }
  // Opened by hand first for the reason of a failure (HDF5 reports only
  // that it failed).
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) {
    throw InputError(option, fmt::format("cannot write \"{}\": {}", path, std::strerror(errno)));
  }
  ::close(fd);
  // HDF5 would print its error stack on stderr; failures are reported by
  // the exceptions of Check instead.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return std::make_unique<Hdf5File>(path, selection);
}

}  // namespace dpmsr
