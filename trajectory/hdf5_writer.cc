// The HDF5 writer (C API of Debian's libhdf5-dev): chunked datasets of
// the full shape whose rows may be cut (an unlimited first dimension),
// created with the file, filled by hyperslabs of buffered rows.
#include "trajectory/hdf5_writer.h"

#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <stdexcept>
#include <system_error>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "model/input_error.h"
#include "model/text_file.h"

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
  Hdf5File(std::unique_ptr<OutputFile> output, const TrajectorySelection& selection);
  void WriteAttributes(const Hdf5Attributes& attributes) override;
  void WriteStep(std::span<const double> x, std::span<const double> v) override;
  void Finish() override;
  std::string FinishIncomplete(const std::string& note) override;

 private:
  // Throws std::runtime_error naming the file and what failed when HDF5
  // returned a negative status or identifier.
  template <typename Status>
  Status Check(Status status, const char* what) const {
    if (status < 0) throw std::runtime_error(fmt::format("{}: HDF5: {} failed", path_, what));
    return status;
  }
  // Check of a call that writes to the file: when it fails with the
  // system's reason left in errno (a full disk), throws std::system_error
  // "PATH: REASON" instead.
  template <typename Call>
  auto CheckWrite(const Call& call, const char* what) const {
    errno = 0;
    const auto status = call();
    if (status < 0 && errno != 0) throw std::system_error(errno, std::generic_category(), path_);
    return Check(status, what);
  }
  Id Dataset(const char* name, hid_t file_type, const std::vector<hsize_t>& shape,
             const std::vector<hsize_t>& chunk);
  void StringAttribute(const char* name, const std::string& value);
  // Writes the buffered rows after the rows already written.
  void WriteGroup();

  // Declared first, so its temporary is removed after the file is closed.
  std::unique_ptr<OutputFile> output_;
  std::string path_;
  hsize_t rows_, columns_, group_rows_;
  hsize_t written_ = 0, buffered_ = 0;
  std::vector<double> x_buffer_, v_buffer_;
  // Declared before the datasets, so closed after them.
  Id file_;
  Id x_, v_, k_;
};

Hdf5File::Hdf5File(std::unique_ptr<OutputFile> output, const TrajectorySelection& selection)
    : output_(std::move(output)),
      path_(output_->path()),
      rows_(static_cast<hsize_t>(selection.NumWrittenSteps())),
      columns_(selection.agents.size()),
      group_rows_(std::clamp<hsize_t>(
          kGroupBytes / (sizeof(double) * std::max<hsize_t>(columns_, 1)), 1, rows_)) {
  // HDF5 reopens the file by name.
  output_->Close();
  file_ =
      Id(Check(H5Fcreate(output_->written_name().c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
               "creating"),
         H5Fclose);
  // A chunk is a group of rows, so each group is one chunk's write.
  x_ = Dataset("x", H5T_IEEE_F64LE, {rows_, columns_}, {group_rows_, columns_});
  v_ = Dataset("v", H5T_IEEE_F64LE, {rows_, columns_}, {group_rows_, columns_});

  const std::vector<int64_t> steps = selection.WrittenSteps();
  k_ = Dataset("k", H5T_STD_I64LE, {rows_},
               {std::min<hsize_t>(rows_, kGroupBytes / sizeof(int64_t))});
  CheckWrite(
      [&] {
        return H5Dwrite(k_.get(), H5T_NATIVE_INT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, steps.data());
      },
      "writing k");
  std::vector<int32_t> numbers(selection.agents.begin(), selection.agents.end());
  for (int32_t& a : numbers) ++a;
  Id agent = Dataset("agent", H5T_STD_I32LE, {columns_}, {});
  CheckWrite(
      [&] {
        return H5Dwrite(agent.get(), H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                        numbers.data());
      },
      "writing agent");
  x_buffer_.resize(group_rows_ * columns_);
  v_buffer_.resize(group_rows_ * columns_);
}

// A dataset of `shape`; chunked by `chunk` with an unlimited first
// dimension (its rows can be cut) unless `chunk` is empty (contiguous).
Id Hdf5File::Dataset(const char* name, hid_t file_type, const std::vector<hsize_t>& shape,
                     const std::vector<hsize_t>& chunk) {
  std::vector<hsize_t> max_shape = shape;
  if (!chunk.empty()) max_shape[0] = H5S_UNLIMITED;
  Id space(Check(H5Screate_simple(static_cast<int>(shape.size()), shape.data(), max_shape.data()),
                 "a dataspace"),
           H5Sclose);
  Id properties(Check(H5Pcreate(H5P_DATASET_CREATE), "dataset properties"), H5Pclose);
  if (!chunk.empty()) {
    Check(H5Pset_chunk(properties.get(), static_cast<int>(chunk.size()), chunk.data()),
          "dataset properties");
  }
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
  for (const auto& pair : {std::pair{&x_, &x_buffer_}, std::pair{&v_, &v_buffer_}}) {
    // Named copies: a lambda may not capture structured bindings (C++20 as
    // clang 14 implements it).
    const auto* const dataset = pair.first;
    const auto* const buffer = pair.second;
    Id rows(Check(H5Dget_space(dataset->get()), "a dataspace"), H5Sclose);
    Check(H5Sselect_hyperslab(rows.get(), H5S_SELECT_SET, start, nullptr, count, nullptr),
          "selecting rows");
    CheckWrite(
        [&] {
          return H5Dwrite(dataset->get(), H5T_NATIVE_DOUBLE, memory.get(), rows.get(), H5P_DEFAULT,
                          buffer->data());
        },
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
  CheckWrite([&] { return x_.Close(); }, "closing x");
  CheckWrite([&] { return v_.Close(); }, "closing v");
  CheckWrite([&] { return k_.Close(); }, "closing k");
  CheckWrite([&] { return file_.Close(); }, "closing the file");
  output_->Commit();
}

std::string Hdf5File::FinishIncomplete(const std::string& note) {
  if (buffered_ > 0) WriteGroup();
  const hsize_t rows[2] = {written_, columns_};
  for (Id* dataset : {&x_, &v_, &k_}) {
    CheckWrite([&] { return H5Dset_extent(dataset->get(), rows); }, "cutting the rows");
  }
  StringAttribute("incomplete", note);
  CheckWrite([&] { return x_.Close(); }, "closing x");
  CheckWrite([&] { return v_.Close(); }, "closing v");
  CheckWrite([&] { return k_.Close(); }, "closing k");
  CheckWrite([&] { return file_.Close(); }, "closing the file");
  return output_->KeepIncomplete();
}

}  // namespace

bool Hdf5Available() { return true; }

std::unique_ptr<Hdf5TrajectoryWriter> OpenHdf5Trajectory(const std::string& path,
                                                         const std::string& option,
                                                         const TrajectorySelection& selection) {
  if (path == "-") {
    throw InputError(option, "HDF5 needs a file, not standard output");
  }
  // HDF5 writes a file at offsets and rewrites its header at the close: a
  // pipe or socket (also as /dev/stdout) cannot take it, and opening a pipe
  // with no reader would block, so both are refused before the open.
  const auto not_seekable = [&](const char* kind) {
    return InputError(option, fmt::format("\"{}\" is {}: HDF5 writes a file at offsets, which "
                                          "it cannot take (give a file; --csv - streams)",
                                          path, kind));
  };
  struct stat target {};
  if (::stat(path.c_str(), &target) == 0) {
    if (S_ISFIFO(target.st_mode)) throw not_seekable("a pipe");
    if (S_ISSOCK(target.st_mode)) throw not_seekable("a socket");
  }
  // Created by hand first for the reason of a failure (HDF5 reports only
  // that it failed).
  auto output = std::make_unique<OutputFile>(path, option);
  // Another file written in place that cannot seek (a terminal).
  if (::lseek(output->fd(), 0, SEEK_CUR) < 0 && errno == ESPIPE) {
    throw not_seekable("a device that cannot seek");
  }
  // No HDF5 cleanup at exit: a file whose close failed (a full disk) stays
  // in HDF5's tables half closed, and closing it again at exit crashes
  // (HDF5 1.10, H5F__close_cb). Every file is closed before a normal exit;
  // after a failure the process ends and its temporary is removed.
  H5dont_atexit();
  // HDF5 would print its error stack on stderr; failures are reported by
  // the exceptions of Check instead.
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  return std::make_unique<Hdf5File>(std::move(output), selection);
}

}  // namespace dpmsr
