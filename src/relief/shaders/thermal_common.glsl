// What both halves of a thermal-erosion step share: the grid, the eight pipes in the order of
// terrain::thermal_dx/dz (pipe k ^ 1 points the opposite way), and the cell this invocation works on.
uniform ivec2 u_size;

const ivec2 pipe_offset[8] = ivec2[8](ivec2(1, 0), ivec2(-1, 0), ivec2(0, 1), ivec2(0, -1), ivec2(1, 1),
                                      ivec2(-1, -1), ivec2(1, -1), ivec2(-1, 1));

bool inside(ivec2 cell) { return cell.x >= 0 && cell.y >= 0 && cell.x < u_size.x && cell.y < u_size.y; }
int index_of(ivec2 cell) { return cell.y * u_size.x + cell.x; }
