"""The Python example runs and draws its figure."""
import os
import subprocess
import sys

from conftest import SOURCE_DIR

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def test_paper_triple_integrator_script_writes_the_figure(tmp_path):
    png = tmp_path / "figure2.png"
    script = SOURCE_DIR / "examples" / "python" / "paper_triple_integrator.py"
    r = subprocess.run([sys.executable, str(script), str(png)], capture_output=True, text=True, timeout=600,
                       env=dict(os.environ), cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "certify --tight at lambda = 13/2: CERTIFIED" in r.stdout
    assert "10 runs, within the certified bounds: True" in r.stdout
    data = png.read_bytes()
    assert data.startswith(PNG_SIGNATURE)
    width, height = int.from_bytes(data[16:20], "big"), int.from_bytes(data[20:24], "big")
    assert (width, height) == (1300, 700)
