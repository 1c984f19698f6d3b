"""An exporter from outside the project: every aircraft's position as CSV."""

import io

from experiments.analysis.export import TextExporter


def positions_csv(ds) -> str:
    out = io.StringIO()
    out.write("time_s,aircraft,east_m,north_m,up_m\n")
    e, n, u = ds.east_m.values, ds.north_m.values, ds.up_m.values
    for i, t in enumerate(ds.time.values):
        for k, ac in enumerate(ds.aircraft.values):
            out.write(f"{t:.3f},{int(ac)},{float(e[i, k])!r},{float(n[i, k])!r},{float(u[i, k])!r}\n")
    return out.getvalue()


CSV_POSITIONS = TextExporter("csv", positions_csv)
