"""The ./mrnav command line (see CLI.md in the project's shared notes and README)."""

import argparse
import sys

from .plugin import MRNavError

COMMANDS = [
    ("demo", "plan on the built-in synthetic phantom"),
    ("gui", "the ParaView GUI with the plugin and the platform fixes loaded"),
    ("centerline", "vessel centerline between an injection site and targets"),
    ("plan", "corridor, closed-loop simulation and gradient waveforms for a path"),
    ("sweep", "a parameter sweep / Monte Carlo ensemble, optionally on MPI ranks"),
    ("paper-figures", "the analogues of the originating paper's figures"),
    ("bench", "timing of the standard scenarios"),
    ("navigate", "closed loop against the built-in scanner simulator"),
]
NOT_BUILT_YET = {"centerline", "plan", "sweep", "paper-figures", "bench", "navigate"}


def _parser():
    parser = argparse.ArgumentParser(
        prog="mrnav",
        description="MRNav: planning and simulation of MRI-powered navigation of a "
        "ferromagnetic sphere through blood vessels.",
        epilog="Run 'mrnav COMMAND --help' for a command's options.",
    )
    commands = parser.add_subparsers(dest="command", metavar="COMMAND", title="commands")
    for name, summary in COMMANDS:
        sub = commands.add_parser(name, help=summary, description=summary)
        if name == "demo":
            sub.add_argument("--out", default="demo-output", metavar="DIR",
                             help="output folder (default: demo-output)")
            sub.add_argument("--shape", default="s-curve",
                             choices=["straight", "helix", "s-curve", "bifurcation"],
                             help="phantom shape (default: s-curve)")
        elif name == "gui":
            sub.add_argument("--state", metavar="FILE.pvsm", help="state file to load")
        else:
            sub.add_argument("options", nargs=argparse.REMAINDER, help=argparse.SUPPRESS)
    return parser


def main(argv):
    parser = _parser()
    if not argv:
        parser.print_help()
        return 2
    args = parser.parse_args(argv)
    try:
        if args.command == "demo":
            from .demo import run_demo

            run_demo(args.out, args.shape)
            return 0
        if args.command == "gui":
            raise MRNavError("'gui' is started by the ./mrnav launcher, not inside pvbatch")
        if args.command in NOT_BUILT_YET:
            raise MRNavError("'%s' is not built yet in this version" % args.command)
    except MRNavError as error:
        print("mrnav: %s" % error, file=sys.stderr)
        return 2
    parser.print_help()
    return 2
