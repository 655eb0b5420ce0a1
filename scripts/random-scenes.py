#!/usr/bin/env python3
"""Writes seeded random scenes for check-render: scenes nobody wrote by hand, to look for cases the
shipped ones miss. Then, for example:

    python3 scripts/random-scenes.py --count 40 --seed 1000 --out /tmp/random-scenes
    bash scripts/check-render-all.sh /tmp/random-scenes/*.json     # every mode and view, 333x217
    for f in /tmp/random-scenes/*.json; do                           # each scene's own size
      build/release/testbed/testbed check-render "$f" --mode deferred-tiled | grep -v "^device:"; done

Each scene has a textured floor and 2-9 shapes. A third of the shapes have a random 3x4 matrix
(shear, mirrors). The others have random Euler angles and per-axis scales of either sign.
- The camera: random; a fifth of the time it grazes the floor, and a third of the time it stands
  among the shapes (geometry cut by the near plane).
- The lights: 1 to 300. A fifth stand around the camera (the camera inside their volumes), a fifth
  on the floor. The radius is 0.1 to 12 m, and the intensity reaches 400 (saturated highlights).
- The size: 1-9 or 17-301 pixels wide, and 1-9 or 13-211 high, unless --width/--height fix it.

The same --seed always gives the same scenes. The meshes and the texture are those of scenes/assets,
named relative to --out.
"""
import argparse
import json
import os
import random
import sys

MODELS = [("floor", "plane.obj", "OBJ"), ("cube", "cube.obj", "OBJ"), ("sphere", "sphere.gltf", "GLTF"),
          ("torus", "torus.gltf", "GLTF"), ("cone", "cone.gltf", "GLTF"), ("cylinder", "cylinder.obj", "OBJ"),
          ("capsule", "capsule.gltf", "GLTF"), ("torus-glb", "torus.glb", "GLB")]


def shape(rng, i):
    e = {"id": f"shape{i}", "model": rng.choice(MODELS[1:])[0], "texture": ["palette"],
         "color": [rng.uniform(0.1, 1) for _ in range(3)], "specular": rng.uniform(0, 1),
         "shininess": rng.choice([1, 2, 8, 32, 128, 500])}
    if rng.random() < 0.3:
        m = [rng.uniform(-1, 1) for _ in range(16)]
        m[3] = m[7] = m[11] = 0.0
        m[15] = 1.0
        m[12], m[13], m[14] = rng.uniform(-3, 3), rng.uniform(-0.8, 1.5), rng.uniform(-3, 3)
        det = m[0] * (m[5] * m[10] - m[6] * m[9]) - m[4] * (m[1] * m[10] - m[2] * m[9]) + m[8] * (m[1] * m[6] - m[2] * m[5])
        if abs(det) < 0.05:  # keep it invertible
            m[0] += 1
            m[5] += 1
            m[10] += 1
        e["matrix"] = m
    else:
        e["translate"] = [rng.uniform(-3, 3), rng.uniform(-0.8, 1.5), rng.uniform(-3, 3)]
        e["eulerAngles"] = [rng.uniform(-180, 180) for _ in range(3)]
        e["scale"] = [rng.choice([-1, 1]) * rng.uniform(0.1, 1.6) for _ in range(3)]
    return e


def scene(rng, assets, width, height):
    floor = {"id": "floor", "model": "floor", "texture": ["palette"], "translate": [0, -1, 0],
             "scale": [rng.uniform(3, 12), 1, rng.uniform(3, 12)], "color": [rng.uniform(0.2, 1) for _ in range(3)],
             "specular": rng.uniform(0, 1), "shininess": rng.choice([1, 4, 16, 64, 300])}
    elements = [floor] + [shape(rng, i) for i in range(rng.randint(2, 9))]
    camera = {"position": [rng.uniform(-6, 6), rng.uniform(-0.5, 6), rng.uniform(-6, 6)],
              "target": [rng.uniform(-1, 1), rng.uniform(-1, 0.5), rng.uniform(-1, 1)], "up": [0, 1, 0],
              "fovY": rng.uniform(20, 100), "near": rng.choice([0.05, 0.1, 0.3, 1.0]), "far": rng.uniform(12, 60)}
    if rng.random() < 0.2:  # grazing the floor
        camera["position"] = [rng.uniform(-5, 5), -1 + rng.uniform(0.01, 0.15), rng.uniform(-5, 5)]
        camera["target"] = [rng.uniform(-8, 8), -1 + rng.uniform(-0.05, 0.2), rng.uniform(-8, 8)]
    if rng.random() < 0.3:  # among the shapes: geometry cut by the near plane
        camera["position"] = [rng.uniform(-2, 2), rng.uniform(-0.7, 1), rng.uniform(-2, 2)]
    count = rng.choice([1, 2, 5, 20, 100, 300])
    lights = []
    for _ in range(count):
        kind = rng.random()
        if kind < 0.2:  # around the camera
            position = [camera["position"][a] + rng.uniform(-1, 1) for a in range(3)]
        elif kind < 0.4:  # on the floor
            position = [rng.uniform(-4, 4), -1.0, rng.uniform(-4, 4)]
        else:
            position = [rng.uniform(-4, 4), rng.uniform(-1.2, 3), rng.uniform(-4, 4)]
        radius = (rng.choice([rng.uniform(0.1, 1), rng.uniform(1, 4), rng.uniform(4, 12)]) if count < 50
                  else rng.uniform(0.1, 1.5))
        intensity = rng.choice([rng.uniform(0.5, 5), rng.uniform(5, 60), rng.uniform(60, 400)])
        lights.append({"position": position, "color": [rng.uniform(0.2, 1) for _ in range(3)],
                       "intensity": intensity, "radius": radius})
    w = width or rng.choice([rng.randint(1, 9), rng.randint(17, 301)])
    h = height or rng.choice([rng.randint(1, 9), rng.randint(13, 211)])
    return {"models": [{"id": i, "VD": "VDmesh", "model": f"{assets}/{f}", "format": fmt} for i, f, fmt in MODELS],
            "textures": [{"id": "palette", "texture": f"{assets}/palette.png", "format": "C"}],
            "instances": [{"technique": "Lit", "elements": elements}], "camera": camera,
            "lights": {"ambient": [rng.uniform(0, 0.1)] * 3, "point": lights},
            "render": {"mode": "forward", "view": "composite", "clearColor": [0.05, 0.05, 0.08], "width": w, "height": h}}


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--count", type=int, default=20, help="scenes to write (default 20)")
    parser.add_argument("--seed", type=int, default=1, help="the first scene's seed; scene k uses seed + k (default 1)")
    parser.add_argument("--out", default="out/random-scenes", help="folder for random-<seed>.json (default out/random-scenes)")
    parser.add_argument("--width", type=int, default=0, help="every scene's width (default: random)")
    parser.add_argument("--height", type=int, default=0, help="every scene's height (default: random)")
    args = parser.parse_args()
    if args.count < 1 or args.width < 0 or args.height < 0 or args.width > 16384 or args.height > 16384:
        sys.exit("random-scenes.py: --count must be at least 1, --width and --height 0 (random) to 16384")
    os.makedirs(args.out, exist_ok=True)
    here = os.path.dirname(os.path.abspath(__file__))
    assets = os.path.relpath(os.path.join(here, "..", "scenes", "assets"), os.path.abspath(args.out))
    for k in range(args.count):
        path = os.path.join(args.out, f"random-{args.seed + k}.json")
        with open(path, "w") as f:
            json.dump(scene(random.Random(args.seed + k), assets, args.width, args.height), f)
    print(f"random-scenes.py: wrote {args.count} scenes into {args.out}")


if __name__ == "__main__":
    main()
