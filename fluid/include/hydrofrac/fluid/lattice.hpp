#pragma once
// A rectangular window of D2Q9 cells carrying He-Luo pressure distributions (paper eqs.
// 19-22), two lattices (pull: stream, then collide), with
//
//   * BGK collision, tau* = 3 nu_lb + 1/2 (eq. 20);
//   * partially saturated cells (Noble-Torczynski, eqs. 23-25): solid fraction eps in [0, 1)
//     and a wall velocity per cell, weight B = eps (tau - 1/2) / ((1 - eps) + (tau - 1/2)) and
//     the extra term Omega_a = p_-a - p_a + p_a^eq(p, v_wall) - p_-a^eq(p, u);
//   * fully solid cells (eps = 1) are walls: not updated; the populations that would come
//     from them bounce back half-way, with the moving-wall term of their wall velocity;
//   * window edges are static walls, or periodic per direction;
//   * a uniform body acceleration and volume sources (injection).
//
// Populations are stored for the non-solid (active) cells only, in row order, and a step
// updates only those: its cost and memory follow the wetted cells, not the window, and a
// fully wetted window is the dense case.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hydrofrac/fluid/d2q9.hpp"

namespace hydrofrac::fluid {

enum class Collision { BGK, TRT };

struct LatticeSettings {
  int nx = 0, ny = 0;
  double tau = 1.0;
  bool periodic_x = false, periodic_y = false;
  // TRT (Ginzburg): the symmetric part relaxes with tau, the antisymmetric one with tau_minus
  // from the magic parameter Lambda = (tau - 1/2)(tau_minus - 1/2); 3/16 puts half-way
  // bounce-back walls exactly for Poiseuille, 1/4 is the most stable near tau -> 1/2.
  Collision collision = Collision::BGK;
  double magic = 0.25;
  // Update runs of cells row-wise with the vectorised row kernels; false sends every cell
  // through the per-cell routine — the reference the row kernels are tested against.
  bool row_kernel = true;
  // Where the mass goes when a partially saturated cell's fluid fraction changes (a wall moving
  // by part of a cell). 0: spread over every fluid cell — the pressure evens out at once, and
  // the fluid a far wall's opening needs arrives there without flowing (docs/results.md: in
  // the KGD more than half of the outer crack's fluid, halving the viscous pressure drop).
  // R > 0: over the fluid cells within R cells of it, so that what a wall draws flows to it; R
  // must span the opening (at R = 6 of a 12-18 cell opening the wall cells' pressure lags the
  // bulk and the crack's load falls 6 %; at 12 it does not). Cells that turn from wall to fluid
  // or back are spread over every fluid cell either way (a flood, docs/fluid.md).
  int wall_mass_radius_cells = 0;
};

class Lattice {
 public:
  explicit Lattice(const LatticeSettings& settings);  // throws std::invalid_argument on tau <= 1/2

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  int cells() const { return nx_ * ny_; }
  int index(int x, int y) const { return y * nx_ + x; }
  double tau() const { return tau_; }
  Collision collision() const { return collision_; }

  // Geometry, per cell. Call refresh_geometry() after changing a solid fraction.
  std::vector<double> solid_fraction;            // eps; 1 = wall
  std::vector<double> wall_ux_lb, wall_uy_lb;    // wall velocity
  // Rebuilds the active list, the neighbour table and the cell kinds, and hands mass over
  // between cells whose fluid fraction changed, the ones that turned from wall to fluid or
  // back too (filling the new ones): the fluid's volume sum (1 - eps) plus what compression
  // stores, sum p / p0, is kept.
  void refresh_geometry();
  // The same when only the solid fractions of `changed` (ascending cell indices) can differ
  // from the last refresh (wall velocities are read by the kernels directly and need none): the
  // cost follows those cells and the active ones, not the window.
  void refresh_geometry(const std::vector<int>& changed);

  void set_body_acceleration(double ax_lb, double ay_lb) { ax_ = ax_lb, ay_ = ay_lb; }
  // Volume source, in cells per step, spread over the given cells (negative = sink).
  void set_source(std::vector<int> cells, double volume_per_step_lb);

  void initialise(double p_lb, double ux_lb, double uy_lb);
  // Sets a cell to equilibrium at pressure p_lb with its current velocity (a pressure-controlled
  // injection); returns the change of the cell's pressure (the volume it took, times K_lb).
  double impose_pressure(int cell, double p_lb);

  // One LB step of every active cell (pull: stream, then collide).
  void step_active();

  // Macroscopic values of a cell (its current populations).
  double pressure(int cell) const;
  void velocity(int cell, double& ux, double& uy) const;
  // Sum of p over non-solid cells: the conserved "mass" of He-Luo (closed, static walls).
  double total_pressure() const;
  const std::vector<int>& active_cells() const { return active_; }
  // A fluid cell's place in active_cells() (its storage slot), -1 for a wall.
  int slot(int cell) const { return slot_[cell]; }

  // pressure() and velocity() of every active cell, in active_cells()' order, in one pass over
  // the populations as they are stored (the diagnostics and the wall loads of every window).
  struct Moments {
    std::vector<double> p, ux, uy;
  };
  void moments(Moments& m) const;
  std::uint64_t steps() const { return steps_; }

  // Populations of a fluid cell (0 for a wall: walls hold none).
  double population(int q, int cell) const {
    const int k = slot_[cell];
    return k < 0 ? 0.0 : base(cur_)[static_cast<std::size_t>(q) * stride_ + k];
  }

  // Whole state, for checkpoints: the fluid cells' populations (the cost follows the crack,
  // not the window: a coupling iteration restores one), the window's geometry, the step count.
  struct State {
    std::vector<int> active;          // the fluid cells, ascending: the slots' order
    std::vector<double> populations;  // direction-major, Q x active.size()
    std::vector<double> solid_fraction, wall_ux, wall_uy;  // per window cell
    std::uint64_t steps = 0;
  };
  void save(State& into) const;  // reuses into's storage
  State save() const;
  // Only the cells fluid before or after are re-kinded. Throws std::invalid_argument, before
  // changing anything, for a state of another window or whose fluid cells are not exactly its
  // non-wall cells.
  void load(const State& state);

 private:
  // One cell: gather along `nb` (source cells; negative codes are walls, see lattice.cpp),
  // collide, write. Shared by both kernels, so they cannot drift apart.
  void update_cell(int cell, const int* nb, const double* src, double* dst) const;
  int neighbour(int x, int y, int q) const;  // source cell of direction q, -1 = wall/outside

  int nx_, ny_;
  double tau_;
  bool periodic_x_, periodic_y_;
  Collision collision_;
  double omega_minus_;
  bool row_kernel_;
  int wall_mass_radius_;
  // The populations are stored for the active cells only, slot k for active_[k] (relayout):
  // a crack's cells lie together in memory, and in the order the kernels take them, whatever
  // rows it crosses (docs/performance.md, "The LB on a crack": across the rows, a window-sized
  // layout ran at 8-30 % of the dense speed).
  std::vector<int> slot_;  // per cell: its slot, -1 for walls
  std::size_t stride_;     // padded slot count per direction
  static std::size_t padded(std::size_t n);
  void relayout(std::vector<int> next, const std::vector<int>& gone);
  double initial_p_ = 0, initial_ux_ = 0, initial_uy_ = 0;  // initialise()'s state, for fresh cells
  // The two lattices, direction-major (q * stride_ + slot). The second starts kSkew doubles
  // (2 KiB) into its allocation: both are page-aligned, and a slot's populations in one would
  // lie at the same address modulo 4 KiB as in the other, so that the loads of the next cells
  // wait on the stores of the last (4K aliasing; measured 1.4x on a band across the rows).
  static constexpr std::size_t kSkew = 256;
  std::vector<double> f_[2];
  double* base(int i) { return f_[i].data() + i * kSkew; }
  const double* base(int i) const { return f_[i].data() + i * kSkew; }
  int cur_ = 0;
  double ax_ = 0, ay_ = 0;
  std::vector<int> source_cells_;
  std::vector<char> is_source_;
  double source_per_cell_ = 0;
  std::vector<int> active_;
  std::vector<int> single_neighbours_;  // Q per Single cell (schedule_work): source cell or wall code
  std::vector<char> wall_;       // solid_fraction >= 1 at the last refresh, per cell
  // How a non-wall cell is updated. Every kernel computes what update_cell computes, to the
  // last bit (same operations in the same order, less products that add exactly nothing), in
  // loops the compiler vectorises:
  //   Plain: fluid (eps = 0), no source, no wall neighbour, inside the window: its sources
  //          are consecutive slots, a run streams (listed when the run is short);
  //   Bounce: fluid (eps = 0), no source, next to a (moving) wall: the bounce-back where a
  //          source is a wall, then the plain arithmetic;
  //   Mixed: partially saturated or a source, inside the window: the same gather, the
  //          partially saturated collision;
  //   (bounce and mixed cells stream in uniform runs where a long run's cells all take the
  //   same directions from walls, as along a straight crack; else they are listed)
  //   Single: window edges (periodic wrap or outside), and every cell with row_kernel off,
  //           through update_cell.
  enum class Kind : char { Wall, Plain, Bounce, Mixed, Single };
  std::vector<Kind> kind_;
  // The active list cut into runs of one kind within a row (Single runs have one cell).
  struct Segment {
    int k = 0;       // position in active_
    int length = 1;  // cells
    Kind kind = Kind::Single;
    unsigned short bounced = 0;  // bounce or mixed runs: bit q set = direction q from walls for every cell
  };
  std::vector<Segment> segments_;
  // The step's work, in order through the wetted region (schedule_work), and the cells before
  // each item (one more entry than items): threads split it by cells.
  struct Work {
    enum What : char { Run, UniformRun, Single, ListedPlain, ListedMixed } what;
    int first, cells;  // position in active_ (runs, Single) or in the list (Listed*); cells
    int position;      // its row, or its column in a flat band
    Kind kind = Kind::Plain;     // UniformRun: Bounce or Mixed
    unsigned short bounced = 0;  // UniformRun: as Segment::bounced
    int neighbours = 0;          // Single: its Q codes' start in single_neighbours_
  };
  std::vector<Work> work_;
  std::vector<int> work_cells_{0};
  void schedule_work();
  // Listed cells, in active order: every mixed cell, and plain ones in runs shorter than
  // kShortRun (a crack across the rows has a few cells per row, and a run's setup would cost
  // more than its cells); listed_plain_ takes those and the bounce cells, listed_mixed_ the
  // mixed ones. The kernels take them kListBlock at a time whatever rows they are
  // in: gather into the block's arrays (offsets made by build_gather), the arithmetic, and back
  // run by run.
  static constexpr int kShortRun = 16, kListBlock = 64;
  struct WallLink {
    int position, direction, wall;  // in the block; q; the wall cell whose velocity enters
  };
  struct Run {
    int position, slot, length;  // in the block; the first cell's slot; cells
  };
  struct ListedCells {
    std::vector<int> cells;
    std::vector<std::ptrdiff_t> from;  // per block, direction, cell: the offset in src it pulls from
    std::vector<WallLink> links;       // bounce-back from moving walls, by block
    std::vector<int> link_begin;       // per block, into links (one past the end last)
    std::vector<Run> runs;             // consecutive slots, by block: the stores back
    std::vector<int> run_begin;        // per block, into runs
  };
  ListedCells listed_plain_, listed_mixed_;
  void build_gather(ListedCells& list) const;
  // A listed block's populations, bounce-back and moving-wall terms included.
  void gather(const ListedCells& list, int first, int n, const double* src, double (*f)[kListBlock]) const;
  template <class CellOf>
  void cell_terms(int n, CellOf cell_of, double* eps, double* wx, double* wy, double* source) const;
  void scatter(const ListedCells& list, int block, const double (*values)[kListBlock], double* dst) const;
  std::vector<char> pending_;  // fresh cells (not filled yet, or filled), during a refresh
  std::vector<double> counted_fraction_;  // eps at the last refresh: the mass held is counted with it
  void update_geometry(const std::vector<int>& changed, bool hand_over);
  std::vector<int> all_cells() const;  // 0 .. cells() - 1
  Kind kind_of(int cell) const;
  // The kinds of `changed` and of the neighbourhoods of `walls_changed`, then the runs.
  // Runs and lists are rebuilt only when a kind changed, walls did, or `force`.
  void classify(const std::vector<int>& changed, const std::vector<int>& walls_changed, bool force);
  void update_plain_run(int first, int last, const double* src, double* dst) const;
  template <bool kTrt>
  void update_plain_run(int first, int last, const double* src, double* dst) const;
  // The plain kernel's arithmetic on n cells: in[q][i] pulled, out[q][i] written.
  template <bool kTrt>
  void collide_plain(int n, const double* const* in, double* const* out) const;
  // The partially saturated collision (TRT for eps = 0 under TRT) on n gathered cells.
  template <bool kTrt>
  void collide_mixed(int n, const double (*f)[kListBlock], const double* eps, const double* wx, const double* wy,
                     const double* source, double* const* out) const;
  void update_uniform_run(const Work& run, const double* src, double* dst) const;
  template <bool kTrt>
  void update_uniform_run(const Work& run, const double* src, double* dst) const;
  // A block of listed cells, first .. last - 1 (first a multiple of kListBlock).
  void update_listed_mixed(int first, int last, const double* src, double* dst) const;
  template <bool kTrt>
  void update_listed_mixed(int first, int last, const double* src, double* dst) const;
  void update_listed_plain(int first, int last, const double* src, double* dst) const;
  template <bool kTrt>
  void update_listed_plain(int first, int last, const double* src, double* dst) const;
  std::uint64_t steps_ = 0;
};

}  // namespace hydrofrac::fluid
