"""The ./mrnav command line (see CLI.md in the project's shared notes and README)."""

import argparse
import sys

from . import defaults
from .plugin import MRNavError

COMMANDS = [
    ("demo", "plan on the built-in synthetic phantom"),
    ("gui", "the ParaView GUI with the plugin and the platform fixes loaded"),
    ("centerline", "vessel centerline between an injection site and targets"),
    ("plan", "corridor, closed-loop simulation and gradient waveforms for a path"),
    ("sweep", "a parameter sweep / Monte Carlo ensemble, optionally on MPI ranks"),
    ("network", "the whole vessel network of a centerline file, with the flow in every branch"),
    ("routes", "the routes through the network from the source to a target, each planned"),
    ("paper-figures", "the analogues of the originating paper's figures"),
    ("bench", "timing of the standard scenarios"),
    ("navigate", "the real-time closed loop over OpenIGTLink (the launcher runs mrnav-navigator)"),
]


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
            sub.add_argument("--shape", choices=defaults.names(defaults.PHANTOM, "Shape"),
                             help="phantom shape (default: %(default)s)")
        elif name == "centerline":
            sub.add_argument("--image", metavar="PATH",
                             help="MR angiogram: .mha/.mhd, .nii/.nii.gz, .vti, or a DICOM folder "
                                  "(this or --surface)")
            sub.add_argument("--surface", metavar="FILE",
                             help="lumen surface, closed or with open (clipped) ends: .vtp, .stl "
                                  "or .vtk (this or --image)")
            sub.add_argument("--unit-scale", type=float, metavar="S",
                             help="surface coordinates times S are mm (10 for cm) "
                                  "(default: %(default)s)")
            sub.add_argument("--voxel-size", type=float, metavar="MM",
                             help="surface input: voxel size of its voxelisation (default "
                                  "%(default)s: the lumen radius at the seeds over 6)")
            sub.add_argument("--source", required=True, metavar="X,Y,Z",
                             help="injection site, patient LPS mm (RAS with --ras) (required)")
            sub.add_argument("--target", action="append", required=True, metavar="X,Y,Z",
                             help="target, patient LPS mm (RAS with --ras); repeat for several "
                                  "paths (required)")
            sub.add_argument("--spacing", type=float, metavar="MM",
                             help="distance between output points, mm (default: %(default)s)")
            sub.add_argument("--ras", action="store_true",
                             help="seeds and output in RAS (3D Slicer, VMTK) instead of LPS; "
                                  "the file records it (default: LPS)")
            sub.add_argument("--out", required=True, metavar="FILE.vtp",
                             help="output polyline (required)")
        elif name == "plan":
            from .plan import add_plan_arguments, add_plan_ranks_argument

            add_plan_arguments(sub)
            add_plan_ranks_argument(sub)
        elif name == "bench":
            from .bench import add_bench_arguments

            add_bench_arguments(sub)
        elif name == "sweep":
            from .sweep import add_sweep_arguments

            add_sweep_arguments(sub)
        elif name == "network":
            from .network import add_network_arguments

            add_network_arguments(sub)
        elif name == "routes":
            from .routes import add_routes_arguments

            add_routes_arguments(sub)
        elif name == "navigate":
            from .navigate import add_navigate_arguments

            add_navigate_arguments(sub)
        elif name == "paper-figures":
            sub.add_argument("--out", required=True, metavar="DIR")
            sub.add_argument("--centerline", metavar="FILE.vtp",
                             help="also draw the figures on this centerline")
            sub.add_argument("--flow-rate", type=float, metavar="ML_PER_S",
                             help="constant flow, and mean of the pulsatile ones "
                                  "(default %(default)s)")
            sub.add_argument("--preset", choices=["paper", "physical"], default="paper",
                             help="model preset (default: the paper's)")
        elif name == "gui":
            sub.add_argument("--state", metavar="FILE.pvsm", help="state file to load")
            sub.add_argument("--data", metavar="DIR",
                             help="look the state's data files up under DIR "
                                  "(e.g. ../shared/data/vmtk for states/plan-aorta.pvsm)")
        else:
            sub.add_argument("options", nargs=argparse.REMAINDER, help=argparse.SUPPRESS)
        if name != "plan":  # the plan options set theirs (plan.add_plan_arguments)
            defaults.apply(sub, name)
    return parser


POINT_OPTIONS = ("--source", "--target", "--gravity-direction", "--start-offset")


def _join_negative_points(argv):
    """argparse takes '-12.5,3,4' for an option; glue such values to their
    option ('--source=-12.5,3,4') so negative coordinates work unquoted."""
    joined, n = [], 0
    while n < len(argv):
        if argv[n] in POINT_OPTIONS and n + 1 < len(argv) and argv[n + 1][:1] == "-" \
                and argv[n + 1][1:2].isdigit() or (argv[n] in POINT_OPTIONS and n + 1 < len(argv)
                                                   and argv[n + 1][:2] == "-."):
            joined.append(argv[n] + "=" + argv[n + 1])
            n += 2
        else:
            joined.append(argv[n])
            n += 1
    return joined


def _os_message(error):
    """'cannot use PATH: REASON' of an OSError, without Python's errno dress."""
    reason = error.strerror or str(error)
    if error.filename is None:
        return reason
    where = "'%s'" % error.filename
    if getattr(error, "filename2", None):
        where += " -> '%s'" % error.filename2
    return "cannot use %s: %s" % (where, reason)


def main(argv):
    argv = _join_negative_points(list(argv))
    parser = _parser()
    if not argv:
        parser.print_help()
        return 2
    try:
        args = parser.parse_args(argv)
    except SystemExit as done:  # --help, or a usage error argparse has said
        return done.code
    try:
        if args.command == "demo":
            from .demo import run_demo

            run_demo(args.out, args.shape)
            return 0
        if args.command == "centerline":
            from .centerline import run_centerline

            run_centerline(args)
            return 0
        if args.command == "plan":
            from .plan import run_plan

            run_plan(args)
            return 0
        if args.command == "bench":
            from .bench import run_bench

            run_bench(args)
            return 0
        if args.command == "sweep":
            from .sweep import run_sweep

            run_sweep(args, argv[argv.index("sweep") + 1:])
            return 0
        if args.command == "network":
            from .network import run_network

            run_network(args)
            return 0
        if args.command == "routes":
            from .routes import run_routes

            run_routes(args)
            return 0
        if args.command == "paper-figures":
            from .paper_figures import run_paper_figures

            run_paper_figures(args)
            return 0
        if args.command == "gui":
            raise MRNavError("'gui' is started by the ./mrnav launcher, not inside pvbatch")
        if args.command == "navigate":
            from .navigate import run_navigate

            return run_navigate(args)
    except MRNavError as error:
        # pvbatch routes sys.stderr through VTK's output window, which is quiet here.
        print("mrnav: %s" % error, file=sys.__stderr__, flush=True)
        return 2
    except OSError as error:
        # A folder that cannot be written, a disk that is full: the user's
        # problem to fix, said in one line.
        print("mrnav: %s" % _os_message(error), file=sys.__stderr__, flush=True)
        return 2
    except Exception:  # a defect, not bad input: say where, on the real stderr
        import traceback

        print("mrnav: internal error (please report):", file=sys.__stderr__)
        traceback.print_exc(file=sys.__stderr__)
        sys.__stderr__.flush()
        return 1
    parser.print_help()
    return 2
