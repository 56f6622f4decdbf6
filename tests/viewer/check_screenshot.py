#!/usr/bin/python3
"""Checks a screenshot of the trajectory viewer: enough pixels of the robot's colour (RAPTOR
orange, shaded) inside a region, i.e. the robot is drawn there and the canvas is not blank.

    check_screenshot.py PNG X0 Y0 X1 Y1 MIN_PIXELS
Exit 0 when at least MIN_PIXELS match; 1 otherwise; 77 (skip) without Debian's python3-pil."""
import sys

try:
    from PIL import Image
except ImportError:
    print("python3-pil is not installed: screenshot check skipped")
    sys.exit(77)

path, x0, y0, x1, y1, need = sys.argv[1], *map(int, sys.argv[2:7])
image = Image.open(path).convert("RGB")
pixels = image.load()
count = 0
for x in range(max(0, x0), min(image.size[0], x1)):
    for y in range(max(0, y0), min(image.size[1], y1)):
        r, g, b = pixels[x, y]
        # orange under Phong shading: red dominant, green about half of it, little blue
        if r > 90 and 0.25 * r < g < 0.8 * r and b < 0.45 * g:
            count += 1
print(f"{count} robot-coloured pixels in ({x0},{y0})-({x1},{y1}) of {image.size}, need {need}")
sys.exit(0 if count >= need else 1)
