#include <iostream>

#include "app/commands.h"
#include "tabular/table_export.h"

namespace tumbledock::app {

int Export(const ExportOptions& options) {
  const tabular::ExportFormat format = tabular::ParseExportFormat(options.format, "--format");
  const tabular::ExportResult r = tabular::ExportTable(options.directory, format, options.out);
  if (!options.quiet) {
    std::cerr << "wrote " << r.path << " (" << r.rows << " " << r.table << ", " << r.columns
              << " columns)\n";
  }
  return kExitSuccess;
}

}  // namespace tumbledock::app
