#!/usr/bin/env python3
"""Writes the committed seed corpora, fuzz/corpus/bvh/ and fuzz/corpus/api/ (deterministic:
running it again gives the same files).

bvh: every C string literal with a BVH hierarchy in tests/*.c and tests/motion/*.c (adjacent
literals joined, escapes decoded, printf %s filled with a few values), hand-written texts, and
the CMU clips of data/mocap/cmu trimmed to 6 frames; each behind a 16-byte control prefix
(fuzz_bvh.c) in a few variants (defaults, CMU scale and first frame, odd defs).
api: programs for fuzz_api.c (op bytes and their arguments) that push, step, sample clips,
record, save and log through re-entrant callbacks, plus some pseudo-random ones.
scripts/fuzz.sh adds the full-length CMU clips as extra seeds at run time."""
import hashlib
import random
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
OUT = ROOT / "fuzz" / "corpus"

ESC = {"n": "\n", "t": "\t", "r": "\r", "0": "\0", "a": "\a", "\\": "\\", '"': '"', "'": "'"}


def c_literals(src: str):
    """Runs of adjacent C string literals, joined and unescaped."""
    code = re.sub(r"/\*.*?\*/", " ", src, flags=re.S)
    for m in re.finditer(r'(?:"(?:[^"\\\n]|\\.)*"\s*)+', code):
        parts = re.findall(r'"((?:[^"\\\n]|\\.)*)"', m.group(0))
        text = "".join(parts)
        out, i = [], 0
        while i < len(text):
            if text[i] == "\\" and i + 1 < len(text):
                out.append(ESC.get(text[i + 1], text[i + 1]))
                i += 2
            else:
                out.append(text[i])
                i += 1
        yield "".join(out)


def bvh_texts():
    texts = []
    for path in sorted(list((ROOT / "tests").glob("*.c")) + list((ROOT / "tests" / "motion").glob("*.c"))):
        for lit in c_literals(path.read_text(errors="replace")):
            if "HIERARCHY" in lit or "ROOT" in lit:
                for fill in ("0.01", "1e-5", "1e38"):
                    texts.append(lit.replace("%s", fill, 1).replace("%s", fill))
    hand = [
        # a full little skeleton with CMU names (maps, retargets, contacts)
        "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation\n"
        + "".join(
            f" JOINT {s}UpLeg\n {{\n  OFFSET {x} -0.1 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
            f"  JOINT {s}Leg\n  {{\n   OFFSET 0 -0.42 0\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
            f"   JOINT {s}Foot\n   {{\n    OFFSET 0 -0.42 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
            f"    JOINT {s}ToeBase\n    {{\n     OFFSET 0 -0.05 0.14\n     CHANNELS 3 Zrotation Yrotation Xrotation\n"
            f"     End Site\n     {{\n      OFFSET 0 0 0.05\n     }}\n    }}\n   }}\n  }}\n }}\n"
            for s, x in (("Left", 0.1), ("Right", -0.1)))
        + " JOINT LowerBack\n {\n  OFFSET 0 0.05 0\n  CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "  JOINT Spine\n  {\n   OFFSET 0 0.12 0\n   CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "   JOINT Spine1\n   {\n    OFFSET 0 0.12 0\n    CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "    JOINT Neck\n    {\n     OFFSET 0 0.15 0\n     CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "     JOINT Head\n     {\n      OFFSET 0 0.08 0\n      CHANNELS 3 Zrotation Yrotation Xrotation\n"
        "      End Site\n      {\n       OFFSET 0 0.15 0\n      }\n     }\n    }\n"
        + "".join(
            f"    JOINT {s}Arm\n    {{\n     OFFSET {x} 0.12 0\n     CHANNELS 3 Zrotation Yrotation Xrotation\n"
            f"     JOINT {s}ForeArm\n     {{\n      OFFSET {x * 1.6} 0 0\n      CHANNELS 3 Zrotation Yrotation Xrotation\n"
            f"      JOINT {s}Hand\n      {{\n       OFFSET {x * 1.3} 0 0\n       CHANNELS 3 Zrotation Yrotation Xrotation\n"
            f"       End Site\n       {{\n        OFFSET {x * 0.4} 0 0\n       }}\n      }}\n     }}\n    }}\n"
            for s, x in (("Left", 0.18), ("Right", -0.18)))
        + "   }\n  }\n }\n}\nMOTION\nFrames: 4\nFrame Time: 0.0333333\n"
        + "".join(" ".join(["0", "0.93", f"{0.05 * f:g}"] + [f"{(7 * f + k) % 13 - 6:g}" for k in range(3 * 16)]) + "\n"
                  for f in range(4)),
        "HIERARCHY\nROOT a\n{\nOFFSET 0 0 0\nCHANNELS 1 Yposition\n}\nMOTION\nFrames: 1\nFrame Time: 1\n0\n",
        "HIERARCHY\nROOT a\r\n{\r\nOFFSET 0 0 0\r\nCHANNELS 3 Xrotation Yrotation Zrotation\r\n}\r\nMOTION\r\nFrames: 2\r\nFrame Time: 60\r\n1e6 -1e6 0\r\n-1e6 1e6 360\r\n",
        "HIERARCHY\nROOT mixamorig:Hips\n{\n\tOFFSET 0 100 0\n\tCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\n"
        "\tJOINT mixamorig:Spine\n\t{\n\t\tOFFSET 0 10 0\n\t\tCHANNELS 3 Xrotation Yrotation Zrotation\n\t\tEnd Site\n\t\t{\n\t\t\tOFFSET 0 10 0\n\t\t}\n\t}\n}\n"
        "MOTION\nFrames: 3\nFrame Time: 0.008333\n0 100 0 0 0 0 1 2 3\n1 101 1 1 1 1 4 5 6\n2 102 2 2 2 2 7 8 9\n",
    ]
    return texts + hand


def trimmed_clip(path: Path, frames: int) -> str:
    text = path.read_text()
    head, motion = text.split("MOTION", 1)
    lines = motion.strip("\n").splitlines()
    ft = next(l for l in lines if l.startswith("Frame Time"))
    data = lines[lines.index(ft) + 1:][:frames]
    return head + "MOTION\nFrames: %d\n%s\n%s\n" % (len(data), ft, "\n".join(data))


def prefixes():
    # fuzz_bvh.c's control bytes: c[0] def mode (bit 7: use the scale c[1]), c[2] first frame, ...
    zero = bytes(16)
    cmu = bytes([0x80, 1, 1, 0, 0, 0, 0, 0, 5, 0xFF, 0x81, 0, 0, 0, 0, 0])
    odd = bytes([0x84, 4, 2, 3, 0x21, 0x43, 1, 0, 200, 0x55, 0x03, 0x85, 0x07, 0x93, 1, 0])
    return [("d", zero), ("c", cmu), ("o", odd)]


def write(dirname: str, name: str, data: bytes, seen: set):
    digest = hashlib.sha1(data).hexdigest()[:12]
    if digest in seen:
        return
    seen.add(digest)
    d = OUT / dirname
    d.mkdir(parents=True, exist_ok=True)
    (d / f"{name}-{digest}").write_bytes(data)


# fuzz_api.c's operations, in its enum order
OPS = ["WORLD_CREATE", "WORLD_DESTROY", "STEP", "WORLDS_STEP", "GRAVITY", "WORLD_QUERY", "CHAR_CREATE",
       "CHAR_DESTROY", "SET_TARGET", "SET_TARGETS", "GET_POSE", "GET_POSES", "BODIES", "FORCE", "IMPULSE",
       "RESET", "ACTIVATE", "ALIGNMENT", "PARAMS", "STATE", "EVENTS", "LOG", "MOTION_LOAD", "MOTION_SAMPLE",
       "MOTION_TARGET", "MOTION_RECORD", "MOTION_SAVE", "MOTION_MISC", "MOTION_DESTROY", "NAMES"]
OP = {n: i for i, n in enumerate(OPS)}
F = {"0": 0, "1": 1, "-1": 2, "0.5": 3, "1.75": 4, "dt": 5, "sub": 6, "10": 7, "100": 8, "1000": 9, "1e5": 10,
     "1e9": 12, "3e38": 13, "nan": 0xE1, "inf": 0xE0}


def api_programs():
    step = [OP["STEP"], 0, F["dt"], 1]
    push = [OP["FORCE"], 0, 0xA0, 2, 0, F["1"], 0, F["0"], 0, F["100"], 3, 0, 0, F["0.5"]]
    progs = {
        "push_steps": [0] + push + step * 12 + [OP["STATE"], 0, OP["EVENTS"], 0, 0x20],
        "two_worlds": [0, OP["WORLD_CREATE"], 1, 0, 0, 0, OP["CHAR_CREATE"], 1, 0, 1, 0x05, 1] + step
                      + [OP["WORLDS_STEP"], 0x20, 0, 1, 2, 3, F["dt"], 1] + [OP["WORLD_DESTROY"], 1] + step,
        "log_reentry": [0, OP["LOG"], 1, 0, 0x20, OP["WORLD_DESTROY"], 3] + push + step * 3
                       + [OP["LOG"], 3, 0, 0x20, OP["STEP"], 0, F["nan"], 1] + step,
        "log_destroy_char": [0, OP["LOG"], 4, 0, 0x20, OP["STEP"], 0, F["-1"], 1] + step * 2,
        "log_step": [0, OP["LOG"], 2, 0, 0x20] + push + [OP["STEP"], 0, F["nan"], 1] * 3 + step,
        "log_off": [0, OP["LOG"], 6, 0, 0x20, OP["WORLD_DESTROY"], 3, OP["STEP"], 0, F["inf"], 1] + step,
        "clip": [0, OP["MOTION_LOAD"], 0, 0, 0, 0, OP["MOTION_SAMPLE"], 0, F["0.5"], 0x40, 1, 0x20,
                 OP["SET_TARGET"], 0, 0, 1] + step * 4 + push + step * 6
                + [OP["MOTION_RECORD"], 0, 1, F["dt"], OP["GET_POSE"], 0, OP["MOTION_RECORD"], 1, 2, 0, 1]
                + [OP["MOTION_SAVE"], 1, 0, OP["MOTION_SAVE"], 0, 0],
        "limp": [0, OP["ACTIVATE"], 0, 0x20] + step * 8 + [OP["RESET"], 0] + step,
        "extreme_pose": [0, OP["SET_TARGET"], 0, 0xC1, 3, 5, F["3e38"], 9, F["1e9"], 20, F["nan"], 4, 3, 1] + step * 3,
        "params": [0, OP["PARAMS"], 0, 3, 60, F["1e9"], 100, F["0"], 110, F["nan"], 1] + push + step * 6,
        "stale": [0, OP["CHAR_DESTROY"], 0, OP["STATE"], 0, OP["CHAR_CREATE"], 0, 0, 0, 0x80, 2, 4, F["3e38"], 8,
                  F["0"], 1, 1, OP["GET_POSE"], 0] + step,
        "alignment": [0, OP["ALIGNMENT"], 0, 1, 2, 0, F["1e5"], 6, F["0"], 1] + push + step * 4,
        # a character def of the smallest accepted size (276 bytes: up to params.c_f) whose params
        # claim the full size: passed as exactly 276 heap bytes, a read past them is an ASan error
        "def_smallest_size": [0, OP["CHAR_CREATE"], 1, 0, 0x80, 1, 0, 69, 0] + step,
        "names": [0x80, OP["NAMES"], 4, ord("h"), ord("e"), ord("a"), ord("d"), 0x20, F["1.75"], OP["NAMES"], 5,
                  ord("b"), ord("e"), ord("l"), ord("l"), ord("y"), 1, F["1e5"]],
    }
    return progs


def main():
    seen = set()
    for i, text in enumerate(bvh_texts()):
        for tag, pre in prefixes():
            write("bvh", f"t{i:03d}{tag}", pre + text.encode("latin-1", errors="replace"), seen)
    for clip in sorted((ROOT / "data" / "mocap" / "cmu").glob("*.bvh")):
        text = trimmed_clip(clip, 6)
        for tag, pre in prefixes()[:2]:
            write("bvh", f"{clip.stem}_6f{tag}", pre + text.encode(), seen)
    for name, prog in api_programs().items():
        write("api", name, bytes(b & 0xFF for b in prog), seen)
    rng = random.Random(1234)
    for i in range(12):
        write("api", f"random{i:02d}", bytes(rng.randrange(256) for _ in range(rng.randrange(16, 200))), seen)
    for d in ("bvh", "api"):
        files = list((OUT / d).iterdir())
        print(f"{d}: {len(files)} seeds, {sum(f.stat().st_size for f in files)} bytes")


if __name__ == "__main__":
    main()
