"""The script each MPI rank of ``mrnav plan --np N`` runs (pvbatch
--symmetric; see ensemble_ranks)."""

import os
import sys

if __name__ == "__main__":
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    from mrnav.ensemble_ranks import rank_main

    status = rank_main(sys.argv[1:])
    # On success the script just ends, so that pvbatch finalises MPI.
    if status:
        sys.exit(status)
