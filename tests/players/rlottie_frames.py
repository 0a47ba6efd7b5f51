"""Renders frames of a Lottie file with rlottie (the rlottie-python wheel) into PNG files.

    python rlottie_frames.py FILE.json|FILE.lottie OUT_DIR FRAME [FRAME ...]

Writes OUT_DIR/frame_N.png for each frame, at the animation's own size, as straight RGBA.
A .lottie archive is opened with zipfile and its manifest's first animation is played.
"""

import json
import sys
import zipfile
from pathlib import Path

from rlottie_python import LottieAnimation


def lottie_json(path: Path) -> str:
    if path.suffix == ".lottie":
        with zipfile.ZipFile(path) as z:
            manifest = json.loads(z.read("manifest.json"))
            first = manifest["animations"][0]["id"]
            return z.read(f"a/{first}.json").decode("utf-8")
    return path.read_text(encoding="utf-8")


def main() -> int:
    path, out = Path(sys.argv[1]), Path(sys.argv[2])
    frames = [int(f) for f in sys.argv[3:]]
    data = lottie_json(path)
    doc = json.loads(data)
    width, height = doc["w"], doc["h"]
    anim = LottieAnimation.from_data(data)
    # rlottie counts the frames from ip to op both included; Lottie's op is the first frame
    # past the end, so rlottie's count is one more.
    total = anim.lottie_animation_get_totalframe()
    if total not in (doc["op"] - doc["ip"], doc["op"] - doc["ip"] + 1):
        print(f"rlottie reads {total} frames, the file has {doc['op'] - doc['ip']}", file=sys.stderr)
        return 1
    out.mkdir(parents=True, exist_ok=True)
    for f in frames:
        image = anim.render_pillow_frame(frame_num=f, width=width, height=height)
        image.save(out / f"frame_{f}.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
