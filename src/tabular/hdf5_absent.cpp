// A build without libhdf5-dev: the HDF5 format is refused as an input error that says how to
// get it (the CSV export still works).
#include "core/error.h"
#include "tabular/table_writers.h"

namespace tumbledock::tabular {

std::unique_ptr<TableWriter> MakeHdf5Writer(const std::string& path, const std::string&,
                                            const std::string&, const std::vector<ColumnSpec>&,
                                            long) {
  throw ConfigError(path, "", "this tumbledock was built without HDF5 (libhdf5-dev was not found "
                              "when it was configured): install it (scripts/install-deps.sh) and "
                              "rebuild, or export --format csv");
}

}  // namespace tumbledock::tabular
