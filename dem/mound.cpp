#include "mound.hpp"

namespace dem {

std::size_t add_rigid_mound(Scene& s, const MoundProfile& m, int mat) {
  const double px[] = {m.toe_x0() - m.apron, m.toe_x0(), m.crest_x0, m.crest_x1(), m.toe_x1(), m.toe_x1() + m.apron};
  const double py[] = {m.base_level, m.base_level, m.crest_level, m.crest_level, m.base_level, m.base_level};
  const std::size_t first = s.walls.size();
  for (int v = 0; v < 5; ++v) {
    if (px[v] == px[v + 1] && py[v] == py[v + 1]) continue;  // a vertical slope or no apron: no segment
    s.add_wall(px[v], py[v], px[v + 1], py[v + 1], mat, s.walls.size() > first);
  }
  return first;
}

}  // namespace dem
