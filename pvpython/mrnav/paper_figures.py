"""``mrnav paper-figures``: the analogues of the originating paper's figures
with its model (``paper`` preset): curvature, flow, Gx, Gy, Gz for
Tp = 100 ms (blue) and 200 ms (red) under constant, normal and high
heart-rate flow, dB/dt per axis, the 3D view of corridor and path, and the
path at nine controller steps as the sphere advances; on the
helix phantom and, when given, on a centerline of the user's.

The helix, not the S-curve: at the S-curve's tightest bend the paper's
additive setpoint V0/(1 + K/K0) + (R_s - R_GC)/R0 falls to zero (pchip
curvature overshoots next to coordinate extrema), and the run stops there,
as the paper's formula predicts."""

import json
import os

from .charts import save_comparison_chart
from .pipeline import PlanPipeline
from .plan import plan_options
from .plugin import MRNavError, load_plugin, quiet_vtk_errors, say
from .scene import render_scene, render_steps

FLOWS = ["constant", "normal", "high"]
BLUE, RED, GREEN = (0.1, 0.3, 0.85), (0.85, 0.1, 0.1), (0.1, 0.6, 0.2)


def _figures_for(name, centerline, out_dir, flow_rate, lumen=None, outline=None, preset="paper"):
    from paraview import servermanager

    runs = {}
    summary = {}
    corridor = None
    for flow in FLOWS:
        for tp in (0.1, 0.2):
            plan = plan_options("--preset", preset, "--flow", flow, "--flow-rate",
                                repr(flow_rate), "--tp", repr(tp))
            try:
                pipeline = PlanPipeline(centerline).configure(plan).run(plan)
            except MRNavError as error:
                raise MRNavError("%s, %s flow, Tp %g s: %s" % (name, flow, tp, error))
            corridor = corridor or pipeline.corridor
            simulator, waveform = pipeline.simulator, pipeline.waveform
            runs[(flow, tp)] = (simulator, waveform)
            field = servermanager.Fetch(simulator).GetFieldData()
            wfield = servermanager.Fetch(waveform).GetFieldData()
            summary["%s, Tp %g s" % (flow, tp)] = {
                "reached_target": bool(field.GetArray("ReachedTarget").GetValue(0)),
                "max_abs_mT_per_m": [wfield.GetArray("MaxAbsGradient").GetComponent(0, c)
                                     for c in range(3)],
                "max_slew_T_per_m_per_s": max(wfield.GetArray("MaxSlewRate").GetComponent(0, c)
                                              for c in range(3)),
                "max_dbdt_T_per_s": max(wfield.GetArray("MaxDbdt").GetComponent(0, c)
                                        for c in range(3)),
                "pns_percent": wfield.GetArray("PnsPercentTotal").GetValue(0),
                "feasible": bool(wfield.GetArray("Feasible").GetValue(0)),
            }
    written = []
    prefix = os.path.join(out_dir, name + "-")
    first = runs[("constant", 0.1)][0]
    written.append(save_comparison_chart(
        [(first, 1, "abscissa_mm", "curvature_per_mm", BLUE, "curvature")],
        prefix + "curvature.png", "Curvature along the path (%s)" % name, "path distance (mm)",
        "curvature (1/mm)"))
    written.append(save_comparison_chart(
        [(runs[(flow, 0.1)][0], 1, "time_s", "flow_ml_per_s", colour, flow)
         for flow, colour in zip(FLOWS, (GREEN, BLUE, RED))],
        prefix + "flow.png", "Blood flow (%s)" % name, "time (s)", "flow (ml/s)"))
    for flow in FLOWS:
        for axis in "xyz":
            column = "g%s_mT_per_m" % axis
            written.append(save_comparison_chart(
                [(runs[(flow, 0.1)][0], 1, "time_s", column, BLUE, "Tp 100 ms"),
                 (runs[(flow, 0.2)][0], 1, "time_s", column, RED, "Tp 200 ms")],
                prefix + "g%s-%s.png" % (axis, flow),
                "G%s, %s flow (%s)" % (axis, flow, name), "time (s)", "gradient (mT/m)"))
        written.append(save_comparison_chart(
            [(runs[(flow, 0.1)][1], 0, "time_s", "dbdt_%s_T_per_s" % axis, colour, axis)
             for axis, colour in zip("xyz", (RED, GREEN, BLUE))],
            prefix + "dbdt-%s.png" % flow, "dB/dt at 0.5 m, %s flow, Tp 100 ms (%s)" % (flow, name),
            "time (s)", "dB/dt (T/s)"))
    written.append(render_scene(lumen, runs[("constant", 0.1)][0], prefix + "scene.png",
                                outline=outline, corridor=corridor))
    written.append(render_steps(lumen, runs[("constant", 0.1)][0], prefix + "steps.png",
                                corridor=corridor))
    with open(prefix + "summary.json", "w") as f:
        json.dump(summary, f, indent=2)
    written.append(prefix + "summary.json")
    return written, summary


def run_paper_figures(args):
    simple = load_plugin()
    quiet_vtk_errors()
    os.makedirs(args.out, exist_ok=True)
    say("mrnav paper-figures: the helix phantom ...")
    phantom = simple.MRNavVesselPhantom(Shape=1)
    lumen = simple.MRNavLumenSurface(Input=phantom, UseIsovalue=1, Isovalue=600.0)
    preset = args.preset
    written, summary = _figures_for("phantom", simple.OutputPort(phantom, 1), args.out,
                                    args.flow_rate, lumen=lumen, outline=phantom, preset=preset)
    if args.centerline:
        if not os.path.isfile(args.centerline):
            raise MRNavError("centerline '%s' does not exist" % args.centerline)
        say("mrnav paper-figures: %s ..." % args.centerline)
        reader = simple.XMLPolyDataReader(FileName=[args.centerline])
        more, _ = _figures_for(os.path.splitext(os.path.basename(args.centerline))[0], reader,
                               args.out, args.flow_rate, preset=preset)
        written += more
    for key, values in summary.items():
        say("mrnav paper-figures: phantom, %s: max |G| %s mT/m, slew %.0f T/m/s, dB/dt %.0f T/s"
            % (key, ", ".join("%.2f" % g for g in values["max_abs_mT_per_m"]),
               values["max_slew_T_per_m_per_s"], values["max_dbdt_T_per_s"]))
    say("mrnav paper-figures: wrote %d files into %s" % (len(written), args.out))
    return written
