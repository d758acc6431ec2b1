// Numeric text tables: the small CSV files a case points to (force and motion histories).
#pragma once
#include <string>
#include <vector>

namespace cosim {

/// Rows of `columns` numbers separated by commas (blanks around them allowed) from `path`. Blank
/// lines and lines starting with '#' are skipped; the first other line is a header and must
/// start with `header` (e.g. "t,u,v,omega"). A bad row throws std::invalid_argument
/// "path:line: expected four numbers header, found 'row'" (the count in words below ten); a file
/// that cannot be read throws "cannot open path". A file without rows gives none.
std::vector<std::vector<double>> read_columns(const std::string& path, const std::string& header, std::size_t columns);

}  // namespace cosim
