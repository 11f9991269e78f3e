// The HDF5 table (layout: tabular/table_export.h) through HDF5's C API (libhdf5-dev 1.10).
#include <hdf5.h>

#include <stdexcept>

#include "tabular/table_export.h"
#include "tabular/table_writers.h"

namespace tumbledock::tabular {
namespace {

/// Deflate level 4: cases.jsonl's columns shrink ≈ 3–5× at little cost over level 9.
constexpr unsigned kDeflateLevel = 4;

/// An HDF5 identifier closed by the matching H5?close when it goes out of scope.
class Id {
 public:
  using Closer = herr_t (*)(hid_t);
  Id() = default;
  Id(hid_t id, Closer close) : id_(id), close_(close) {}
  Id(Id&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
  Id& operator=(Id&& o) noexcept {
    Reset();
    id_ = o.id_;
    close_ = o.close_;
    o.id_ = -1;
    return *this;
  }
  ~Id() { Reset(); }
  hid_t get() const { return id_; }
  /// Gives up ownership (the caller closes it).
  hid_t Release() {
    const hid_t id = id_;
    id_ = -1;
    return id;
  }
  void Reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = -1;
  }

 private:
  hid_t id_ = -1;
  Closer close_ = nullptr;
};

class Hdf5Writer : public TableWriter {
 public:
  Hdf5Writer(const std::string& path, const std::string& group, const std::string& source,
             const std::vector<ColumnSpec>& columns, long rows)
      : path_(path), columns_(columns) {
    // HDF5 prints its own error stack to stderr by default: every call is checked here instead.
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    file_ = Id(Check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), "create"),
               H5Fclose);
    group_ = Id(Check(H5Gcreate2(file_.get(), group.c_str(), H5P_DEFAULT, H5P_DEFAULT,
                                 H5P_DEFAULT), "create the group of"),
                H5Gclose);
    text_type_ = Id(Check(H5Tcopy(H5T_C_S1), "make a string type for"), H5Tclose);
    Check(H5Tset_size(text_type_.get(), H5T_VARIABLE), "make a string type for");
    Check(H5Tset_cset(text_type_.get(), H5T_CSET_UTF8), "make a string type for");
    std::vector<std::string> names;
    for (const ColumnSpec& c : columns_) {
      datasets_.push_back(CreateDataset(c));
      names.push_back(c.name);
    }
    WriteTextListAttribute(group_.get(), "columns", names);
    WriteTextAttribute(group_.get(), "source", source);
    const long long row_count = rows;
    Id space(Check(H5Screate(H5S_SCALAR), "write attributes of"), H5Sclose);
    Id attribute(Check(H5Acreate2(group_.get(), "rows", H5T_NATIVE_LLONG, space.get(),
                                  H5P_DEFAULT, H5P_DEFAULT), "write attributes of"),
                 H5Aclose);
    Check(H5Awrite(attribute.get(), H5T_NATIVE_LLONG, &row_count), "write attributes of");
  }

  void Append(const RowBlock& block) override {
    const hsize_t start = written_;
    const hsize_t count = static_cast<hsize_t>(block.Rows());
    const hsize_t total = start + count;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const hid_t set = datasets_[c].get();
      Check(H5Dset_extent(set, &total), "extend a dataset of");
      Id file_space(Check(H5Dget_space(set), "write"), H5Sclose);
      Check(H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &start, nullptr, &count,
                                nullptr), "write");
      Id memory_space(Check(H5Screate_simple(1, &count, nullptr), "write"), H5Sclose);
      const ColumnCells& cells = block.Cells(c);
      const void* data = nullptr;
      hid_t memory_type = -1;
      std::vector<const char*> texts;
      switch (columns_[c].type) {
        case ColumnType::kInteger: data = cells.integers.data(); memory_type = H5T_NATIVE_INT64; break;
        case ColumnType::kNumber: data = cells.numbers.data(); memory_type = H5T_NATIVE_DOUBLE; break;
        case ColumnType::kBoolean: data = cells.booleans.data(); memory_type = H5T_NATIVE_INT8; break;
        case ColumnType::kText:
          for (const std::string& t : cells.texts) texts.push_back(t.c_str());
          data = texts.data();
          memory_type = text_type_.get();
          break;
      }
      Check(H5Dwrite(set, memory_type, memory_space.get(), file_space.get(), H5P_DEFAULT, data),
            "write");
    }
    written_ = total;
  }

  void Close() override {
    datasets_.clear();
    text_type_.Reset();
    group_.Reset();
    Check(H5Fflush(file_.get(), H5F_SCOPE_GLOBAL), "flush");
    Check(H5Fclose(file_.Release()), "close");  // checked: the data reach the disk here
  }

 private:
  hid_t Check(hid_t result, const char* what) const {
    if (result < 0) throw std::runtime_error(std::string("cannot ") + what + " " + path_ + " (HDF5)");
    return result;
  }

  Id CreateDataset(const ColumnSpec& c) {
    const hsize_t initial = 0;
    const hsize_t unlimited = H5S_UNLIMITED;
    Id space(Check(H5Screate_simple(1, &initial, &unlimited), "create a dataset of"), H5Sclose);
    Id properties(Check(H5Pcreate(H5P_DATASET_CREATE), "create a dataset of"), H5Pclose);
    const hsize_t chunk = kExportBlockRows;
    Check(H5Pset_chunk(properties.get(), 1, &chunk), "create a dataset of");
    Check(H5Pset_shuffle(properties.get()), "create a dataset of");
    Check(H5Pset_deflate(properties.get(), kDeflateLevel), "create a dataset of");
    hid_t file_type = H5T_STD_I64LE;
    switch (c.type) {
      case ColumnType::kInteger: file_type = H5T_STD_I64LE; break;
      case ColumnType::kNumber: file_type = H5T_IEEE_F64LE; break;
      case ColumnType::kBoolean: file_type = H5T_STD_I8LE; break;
      case ColumnType::kText: file_type = text_type_.get(); break;
    }
    Id set(Check(H5Dcreate2(group_.get(), c.name.c_str(), file_type, space.get(), H5P_DEFAULT,
                            properties.get(), H5P_DEFAULT), "create a dataset of"),
           H5Dclose);
    WriteTextAttribute(set.get(), "units", c.unit);
    WriteTextAttribute(set.get(), "type", ToString(c.type));
    return set;
  }

  /// A scalar variable-length UTF-8 string: h5py reads it as str, MATLAB's h5readatt as char.
  void WriteTextAttribute(hid_t owner, const char* name, const std::string& value) {
    Id space(Check(H5Screate(H5S_SCALAR), "write attributes of"), H5Sclose);
    Id attribute(Check(H5Acreate2(owner, name, text_type_.get(), space.get(), H5P_DEFAULT,
                                  H5P_DEFAULT), "write attributes of"),
                 H5Aclose);
    const char* text = value.c_str();
    Check(H5Awrite(attribute.get(), text_type_.get(), &text), "write attributes of");
  }

  void WriteTextListAttribute(hid_t owner, const char* name, const std::vector<std::string>& values) {
    const hsize_t n = values.size();
    Id space(Check(H5Screate_simple(1, &n, nullptr), "write attributes of"), H5Sclose);
    Id attribute(Check(H5Acreate2(owner, name, text_type_.get(), space.get(), H5P_DEFAULT,
                                  H5P_DEFAULT), "write attributes of"),
                 H5Aclose);
    std::vector<const char*> pointers;
    for (const std::string& v : values) pointers.push_back(v.c_str());
    Check(H5Awrite(attribute.get(), text_type_.get(), pointers.data()), "write attributes of");
  }

  std::string path_;
  const std::vector<ColumnSpec> columns_;  // a copy: the writer outlives the reader's schema
  Id file_, group_, text_type_;
  std::vector<Id> datasets_;
  hsize_t written_ = 0;
};

}  // namespace

std::unique_ptr<TableWriter> MakeHdf5Writer(const std::string& path, const std::string& group,
                                            const std::string& source,
                                            const std::vector<ColumnSpec>& columns, long rows) {
  return std::make_unique<Hdf5Writer>(path, group, source, columns, rows);
}

}  // namespace tumbledock::tabular
