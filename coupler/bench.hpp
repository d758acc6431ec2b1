// `coupler bench`: the round trip of one coupling window between stand-in solvers.
//
//   coupler bench --panels N [--windows W] [--scheme parallel|serial] [--layout coordinator|in-solver]
//
// The coupler makes a segment as `coupler run` does and starts itself twice as `coupler stand-in
// --side flume|dem ...` (hidden): two child processes that attach through Endpoint, publish and
// check N panels, and per window exchange N pressures (flume -> DEM) and N velocities u, v
// (DEM -> flume), every value checked against the window that made it. No physics: what is
// measured is the transport, the waits and the window logic of a real run.
//
// Layouts (where the window logic runs):
//   coordinator  the coupler process opens and closes every window (Coordinator::run_window), as
//                in `coupler run`: two wake-ups on the path of every window;
//   in-solver    the flume's side opens the DEM's window itself and waits for its answer; the
//                coupler only supervises (Coordinator::check_sides every few ms: errors, dead
//                or silent sides).
// The flume side times each window from its start to the next window's start (what a solver
// sees as the cost of a window); the first windows (a tenth, at least 200) are dropped.
// Prints one line: `panels N median_us M p99_us P`.
#pragma once

namespace coupler {

/// `coupler bench ...` and `coupler stand-in ...` (argv[1] names which); returns the exit code.
int bench_main(int argc, char** argv);

}  // namespace coupler
