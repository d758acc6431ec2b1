#include "cosim/columns.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace cosim {

namespace {
std::string count_word(std::size_t n) {
  static const char* words[] = {"zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine"};
  return n < 10 ? words[n] : std::to_string(n);
}
}  // namespace

std::vector<std::vector<double>> read_columns(const std::string& path, const std::string& header, std::size_t columns) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("cannot open " + path);
  std::vector<std::vector<double>> rows;
  std::string line;
  bool seen_header = false;
  for (int no = 1; std::getline(in, line); ++no) {
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::string where = path + ":" + std::to_string(no) + ": ";
    if (!seen_header) {
      seen_header = true;
      std::string h = line;
      h.erase(std::remove_if(h.begin(), h.end(), [](char c) { return c == ' ' || c == '\t' || c == '\r'; }), h.end());
      if (h.rfind(header, 0) != 0) throw std::invalid_argument(where + "expected the header " + header);
      continue;
    }
    std::string cells = line;
    std::replace(cells.begin(), cells.end(), ',', ' ');
    std::istringstream ss(cells);
    std::vector<double> r(columns);
    bool ok = true;
    for (double& v : r) ok = ok && static_cast<bool>(ss >> v);
    if (!ok || !(ss >> std::ws).eof())
      throw std::invalid_argument(where + "expected " + count_word(columns) + " numbers " + header + ", found '" +
                                  line + "'");
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace cosim
