"""``mfm export fmu MODEL --out FILE.fmu [--fmi 2|3] [--kind me|cs|both] [--param NAME=VALUE ...]``.

MODEL as for the other commands (a ready model, a model file or a URDF); the FMU's parameter
start values are the model's defaults with ``--param`` over them; ``--input NAME`` (repeat)
chooses the inputs (default: the motors); ``--initial`` sets start values of the state;
``--step`` is the internal step of Co-Simulation; ``--no-directional-derivatives`` leaves out the
exact Jacobians. ``--osp`` also writes
``<name>_OspModelDescription.xml`` beside the FMU, where the Open Simulation Platform reads it.
"""

from __future__ import annotations

import os

__all__ = ["register", "cmd_export_fmu"]


def cmd_export_fmu(args) -> int:
    """Export a model as an FMU (see :func:`mfm_sym.export.export_fmu`); bad options raise
    :class:`~mfm_sym.export.ExportError` (a ValueError: one line, exit code 2)."""
    from ..cli import Progress, _derive, _target_and_values
    from .fmu import export_fmu
    from .osp import write_osp_model_description
    from .variables import ExportError

    if not args.out.endswith(".fmu"):
        raise ExportError(f"--out {args.out}: an FMU's file name ends in .fmu")
    target, params, initial = _target_and_values(args)
    dm = _derive(target, args.quiet)
    unknown = sorted(set(params) - set(dm.parameters))
    if unknown:
        raise ExportError(f"--param: model {dm.model.name!r} has no parameter(s) {', '.join(unknown)} "
                       f"(parameters: {', '.join(dm.parameters) or 'none'})")
    inputs = None
    if args.input:
        inputs = [n.strip() for item in args.input for n in item.split(",") if n.strip()]
        if inputs == ["none"]:
            inputs = []
    units = {}
    if os.path.isfile(args.model) and not args.model.lower().endswith(".urdf"):  # a model file: its units
        from ..model_file import load_model_file

        units = {k: v for k, v in load_model_file(args.model).units.items() if k in dm.parameters}
    with Progress(f"exporting {dm.model.name} (FMI {args.fmi}, {args.kind})", enabled=not args.quiet):
        path = export_fmu(dm, args.out, fmi_version=args.fmi, kind=args.kind, parameters=params,
                          inputs=inputs, initial=initial, step=args.step, stop_time=args.stop_time,
                          directional_derivatives=not args.no_directional_derivatives, units=units)
    print(f"wrote {path}")
    if args.osp:
        try:
            print(f"wrote {write_osp_model_description(path)}")
        except KeyError:
            raise ExportError(f"model {dm.model.name!r} has no inputs, so no OspModelDescription.xml to write") from None
    return 0


def register(subparsers) -> None:
    """Add ``mfm export fmu`` to the ``mfm`` parser."""
    from ..cli import _common, _urdf_arguments

    p = subparsers.add_parser("export", help="export a model for other tools (FMU)",
                              description="Export a model for other tools.")
    sub = p.add_subparsers(title="formats", dest="format", metavar="FORMAT", parser_class=type(p))
    f = sub.add_parser("fmu", help="a Functional Mock-up Unit (FMI 2 or 3, Model Exchange and/or Co-Simulation)",
                       description="Write an FMU: the generated C, modelDescription.xml and a binary built with the "
                                   "local C compiler. Co-Simulation steps with the Lie-group RK4 at --step.")
    f.add_argument("model", metavar="MODEL", help="a ready model name (see 'mfm models'), the path of a model "
                   "file (.toml) or of a URDF (.urdf)")
    f.add_argument("--out", required=True, metavar="FILE.fmu", help="the FMU to write")
    f.add_argument("--fmi", type=int, choices=(2, 3), default=2, help="FMI version (default 2)")
    f.add_argument("--kind", choices=("me", "cs", "both"), default="both",
                   help="Model Exchange, Co-Simulation or both (default)")
    f.add_argument("--param", action="append", metavar="NAME=VALUE", help="a parameter's start value (repeat, or "
                   "separate by commas)")
    f.add_argument("--input", action="append", metavar="NAME", help="a parameter that becomes an input (repeat; "
                   "default: the motors' torques and forces; 'none' for no inputs)")
    f.add_argument("--initial", action="append", metavar="NAME=VALUE", help="a start value of the state: a "
                   "coordinate, a speed or roll1/pitch1/yaw1")
    f.add_argument("--step", type=float, default=0.01, metavar="DT",
                   help="Co-Simulation: the internal step of the Lie-group RK4 [s] (default 0.01)")
    f.add_argument("--stop-time", type=float, default=10.0, metavar="T",
                   help="the DefaultExperiment's stop time [s] (default 10)")
    f.add_argument("--no-directional-derivatives", action="store_true",
                   help="leave out the exact Jacobians (they take seconds to derive for a large model)")
    f.add_argument("--osp", action="store_true", help="also write <name>_OspModelDescription.xml beside the FMU")
    _urdf_arguments(f)
    _common(f)
    f.set_defaults(handler=cmd_export_fmu)
    _common(p)
    p.set_defaults(handler=lambda args: (p.print_help(), 2)[1])
