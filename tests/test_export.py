"""Exports of a saved run: the geodetic conversion against known lengths, KML and ACMI that parse and
carry the run, the re-plot and its GIF."""

import math
import xml.etree.ElementTree as ET

import numpy as np
import pytest

from experiments.apps.cli import main
from experiments.analysis.export import compass_deg, enu_to_geodetic
from experiments.analysis.outputs import read_dataset

from .conftest import CONFIGS
from .png_checks import assert_png_figure

KML_NS = {"k": "http://www.opengis.net/kml/2.2"}
ORIGIN = (43.5649, 1.4816, 150.0)  # imav2017's origin (the config default)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("export") / "run"
    assert main(["run", str(CONFIGS / "imav2017.yaml"), "--set", "duration_s=20", "--out", str(out), "--quiet",
                 "--no-plots"]) == 0
    return out


def test_flat_earth_matches_the_length_of_a_degree_at_the_origin():
    # lengths of a degree on WGS-84 at latitude phi (series of the standard geodesy tables)
    phi = math.radians(ORIGIN[0])
    m_per_deg_lat = 111132.92 - 559.82 * math.cos(2 * phi) + 1.175 * math.cos(4 * phi)
    m_per_deg_lon = 111412.84 * math.cos(phi) - 93.5 * math.cos(3 * phi) + 0.118 * math.cos(5 * phi)
    lat, lon, alt = enu_to_geodetic([0.0, 100.0], [100.0, 0.0], [5.0, 0.0], ORIGIN)
    assert (lat[0] - ORIGIN[0]) * m_per_deg_lat == pytest.approx(100.0, rel=1e-5)
    assert (lon[1] - ORIGIN[1]) * m_per_deg_lon == pytest.approx(100.0, rel=1e-5)
    assert lon[0] == ORIGIN[1] and lat[1] == ORIGIN[0] and alt[0] == 155.0


def test_compass_heading_is_90_minus_the_enu_angle():
    np.testing.assert_allclose(compass_deg(np.array([0.0, math.pi / 2, math.pi, -math.pi / 2])),
                               [90.0, 0.0, 270.0, 180.0], atol=1e-12)


def _local(lat, lon):
    """Back to local metres with the same small-area approximation, for comparisons with the log."""
    from fdm.earth import radii_of_curvature

    r_m, r_n = radii_of_curvature(ORIGIN[0])
    return (np.radians(lon - ORIGIN[1]) * r_n * math.cos(math.radians(ORIGIN[0])),
            np.radians(lat - ORIGIN[0]) * r_m)


def test_kml_is_xml_with_one_track_per_aircraft_on_the_logged_path(run_dir):
    assert main(["export", str(run_dir), "--kml"]) == 0
    ds = read_dataset(run_dir / "timeseries.nc")
    root = ET.parse(run_dir / "imav2017.kml").getroot()
    assert root.tag == "{http://www.opengis.net/kml/2.2}kml"
    marks = root.findall("k:Document/k:Placemark", KML_NS)
    tracks = {m.find("k:name", KML_NS).text: m.find("k:LineString", KML_NS) for m in marks}
    assert set(tracks) == {"aircraft 1", "aircraft 2", "aircraft 3", "target circle"}
    for k, ac in enumerate(ds.aircraft.values):
        line = tracks[f"aircraft {ac}"]
        assert line.find("k:altitudeMode", KML_NS).text == "absolute"
        pts = np.array([[float(v) for v in p.split(",")] for p in line.find("k:coordinates", KML_NS).text.split()])
        assert pts.shape == (ds.sizes["time"], 3)
        east, north = _local(pts[:, 1], pts[:, 0])
        # 7 decimals of a degree: 1.1 cm in latitude, 0.8 cm in longitude here
        np.testing.assert_allclose(east, ds.east_m.values[:, k], atol=0.02)
        np.testing.assert_allclose(north, ds.north_m.values[:, k], atol=0.02)
        np.testing.assert_allclose(pts[:, 2], ORIGIN[2] + ds.up_m.values[:, k], atol=0.006)


def test_acmi_has_the_tacview_header_and_one_frame_per_sample(run_dir):
    out = run_dir / "track.acmi"
    assert main(["export", str(run_dir), "--acmi", "--output", str(out)]) == 0
    ds = read_dataset(run_dir / "timeseries.nc")
    lines = out.read_text().splitlines()
    assert lines[0] == "FileType=text/acmi/tacview" and lines[1] == "FileVersion=2.2"
    assert lines[2].startswith("0,ReferenceTime=") and lines[2].endswith("Z")
    frames, current = {}, None
    for line in lines[3:]:
        if line.startswith("#"):
            current = float(line[1:])
            frames[current] = {}
        elif not line.startswith("0,"):
            obj, _, props = line.partition(",")
            fields = dict(p.split("=", 1) for p in props.split(","))
            frames[current][obj] = fields
    assert list(frames) == pytest.approx(list(ds.time.values))
    first = frames[0.0]
    assert set(first) == {"101", "102", "103"}
    assert all(f["Type"] == "Air+FixedWing" and "Color" in f and "Name" in f for f in first.values())
    i = ds.sizes["time"] - 1
    for k, obj in enumerate(("101", "102", "103")):
        lon, lat, alt, roll, pitch, yaw = (float(v) for v in frames[ds.time.values[i]][obj]["T"].split("|"))
        east, north = _local(np.array(lat), np.array(lon))
        assert east == pytest.approx(ds.east_m.values[i, k], abs=0.02)
        assert north == pytest.approx(ds.north_m.values[i, k], abs=0.02)
        assert alt == pytest.approx(ORIGIN[2] + ds.up_m.values[i, k], abs=0.01)
        assert roll == pytest.approx(math.degrees(ds.bank_rad.values[i, k]), abs=0.06)
        assert pitch == 0.0  # the kinematic model flies level
        expected_yaw = (90.0 - math.degrees(ds.heading_rad.values[i, k])) % 360.0
        assert (yaw - expected_yaw + 180.0) % 360.0 - 180.0 == pytest.approx(0.0, abs=0.06)


def test_replot_and_gif_from_the_saved_run(run_dir):
    from PIL import Image

    assert main(["plot", str(run_dir), "--gif"]) == 0
    # each figure at its figsize (experiments/analysis/plots.py) x 110 dpi, with the lines it draws: the three
    # aircraft (colour cycle C0-C2), the allowed area (tab:red) and the circle (black); the two edges
    cycle = ["C0", "C1", "C2"]
    plots = run_dir / "plots"
    assert_png_figure(plots / "trajectories.png", (6.4, 6.4), cycle + ["tab:red", "k"])
    assert_png_figure(plots / "phase_errors.png", (8, 4), cycle[:2])
    assert_png_figure(plots / "overview.png", (13, 6), cycle + ["tab:red", "k"])
    with Image.open(run_dir / "plots" / "animation.gif") as gif:
        assert gif.format == "GIF"
        assert gif.n_frames == 11  # 20 s at one frame per 2 s of flight, both ends included
    assert not list(run_dir.rglob("*.tmp*"))


def test_export_of_a_folder_without_a_run_is_bad_input(tmp_path, capsys):
    assert main(["export", str(tmp_path), "--kml"]) == 2
    err = capsys.readouterr().err.strip()
    assert "no timeseries.nc" in err and len(err.splitlines()) == 1
