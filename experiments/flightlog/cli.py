"""``dcfsim flightlog import|compare``: the commands' bodies (the parsers are in experiments.apps.cli).

Exit status 0 done, 2 a file that is not a Paparazzi telemetry export of a GVF flight, or an output folder
that may not be used (one line on stderr naming what is wrong).
"""

from __future__ import annotations

import sys

EXIT_OK, EXIT_BAD_INPUT = 0, 2


def run_flightlog(args) -> int:
    from experiments.flightlog.compare import compare_log, import_log
    from experiments.flightlog.reader import FlightLogError

    try:
        if args.flightlog_command == "import":
            r = import_log(args.log, args.out, overwrite=args.overwrite)
            print(f"{args.log.name}: {r['rows']} rows, {len(r['segments'])} block segments"
                  f" -> {args.out / 'flightlog.nc'}")
            return EXIT_OK
        if args.bootstrap < 10:
            print(f"dcfsim: error: --bootstrap: at least 10 resamples, got {args.bootstrap}", file=sys.stderr)
            return EXIT_BAD_INPUT
        r = compare_log(args.log, args.out, n_boot=args.bootstrap, six_dof=args.six_dof, overwrite=args.overwrite)
    except FlightLogError as err:
        print(f"dcfsim: error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"{args.log.name}: {len(r['blocks'])} GVF blocks compared -> {args.out / 'report.json'}")
    return EXIT_OK
