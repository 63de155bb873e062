"""examples/froc.py runs without a display and writes its PNG (docs/python.md)."""
import os
import subprocess
import sys

EXAMPLE = os.path.join(os.path.dirname(__file__), "..", "..", "examples", "froc.py")


def test_froc_example_writes_a_png(tmp_path):
    out = tmp_path / "froc.png"
    r = subprocess.run([sys.executable, EXAMPLE, str(out)], capture_output=True, text=True,
                       env={**os.environ, "MPLBACKEND": "Agg"})
    assert r.returncode == 0, r.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    lines = {line.split()[0]: line for line in r.stdout.splitlines() if line.split()}
    assert "lumen_profile" in lines and "stenosis_map" in lines
