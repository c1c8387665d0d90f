"""Started by `./mrnav gui --state FILE --data DIR` as the GUI's --script:
loads the state with its data files looked up under DIR, as the Load State
dialog's "Search files under specified directory" does."""

import os

from paraview import simple

simple.LoadState(os.environ["MRNAV_STATE"], data_directory=os.environ["MRNAV_DATA_DIR"])
simple.Render()
