// `vsgrasp record --controller C --scenario S --episodes N --seed K --out DIR [--all]` (docs/learning.md):
// runs the episodes as `vsgrasp run` does, recording every servo frame and its command (DIR/run, the run
// folder), then writes the demonstrations as one HDF5 file in robomimic's layout, DIR/demos.hdf5, by the
// Python script <assets>/record/write_demos.py (Debian's python3-h5py).
#pragma once

namespace CLI {
class App;
}

namespace vsgrasp::runs {

void add_record_command(CLI::App& app);

}  // namespace vsgrasp::runs
