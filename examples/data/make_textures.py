#!/usr/bin/env python3
"""Draws the animal pictures the chase scenes of handbook 2.2 put on their rectangles
(cats_and_dog1/2, rabbit_and_dogs): dog.png, cat.png, rabbit.png — simple side-view
silhouettes made of ellipses, polygons and thick strokes, anti-aliased by 4x4 supersampling,
on a transparent background. Standard library only (zlib for the PNG).

    python3 examples/data/make_textures.py   # rewrites the three PNGs next to this file
"""
import math
import os
import struct
import zlib

SS = 4  # supersampling a side


def ellipse(cx, cy, rx, ry, angle=0.0):
    c, s = math.cos(math.radians(angle)), math.sin(math.radians(angle))
    def inside(x, y):
        dx, dy = x - cx, y - cy
        u, v = c * dx + s * dy, -s * dx + c * dy
        return (u / rx) ** 2 + (v / ry) ** 2 <= 1
    return inside


def polygon(points):
    def inside(x, y):
        odd = False
        for (x1, y1), (x2, y2) in zip(points, points[1:] + points[:1]):
            if (y1 > y) != (y2 > y) and x < x1 + (y - y1) / (y2 - y1) * (x2 - x1):
                odd = not odd
        return odd
    return inside


def stroke(points, width):
    """A polyline of the given width (round joints)."""
    def inside(x, y):
        for (x1, y1), (x2, y2) in zip(points, points[1:]):
            dx, dy = x2 - x1, y2 - y1
            t = max(0.0, min(1.0, ((x - x1) * dx + (y - y1) * dy) / (dx * dx + dy * dy)))
            if math.hypot(x - x1 - t * dx, y - y1 - t * dy) <= width / 2:
                return True
        return False
    return inside


def render(width, height, layers):
    """layers: (colour (r, g, b), [shape, ...]) painted in order; y grows downwards."""
    rgba = bytearray(width * height * 4)
    for j in range(height):
        for i in range(width):
            acc = [0.0, 0.0, 0.0, 0.0]
            for sj in range(SS):
                for si in range(SS):
                    x, y = i + (si + 0.5) / SS, j + (sj + 0.5) / SS
                    colour = None
                    for col, shapes in layers:
                        if any(shape(x, y) for shape in shapes):
                            colour = col
                    if colour is not None:
                        acc[0] += colour[0]; acc[1] += colour[1]; acc[2] += colour[2]; acc[3] += 255
            n = SS * SS
            a = acc[3] / n
            k = (j * width + i) * 4
            if a > 0:
                rgba[k:k + 4] = bytes([round(acc[0] * 255 / acc[3]), round(acc[1] * 255 / acc[3]),
                                       round(acc[2] * 255 / acc[3]), round(a)])
    return rgba


def write_png(path, width, height, rgba):
    raw = b"".join(b"\x00" + bytes(rgba[j * width * 4:(j + 1) * width * 4]) for j in range(height))
    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)
    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def dog():
    brown, dark, white = (150, 90, 40), (70, 40, 15), (250, 250, 250)
    body = [ellipse(60, 52, 34, 17), stroke([(36, 58), (32, 88)], 9), stroke([(48, 60), (50, 88)], 9),
            stroke([(74, 60), (72, 88)], 9), stroke([(86, 58), (92, 88)], 9),
            stroke([(26, 46), (14, 30), (10, 18)], 6),  # the tail, raised
            ellipse(96, 32, 16, 14), ellipse(112, 38, 12, 7)]  # head and snout
    return 128, 96, [(brown, body), (dark, [polygon([(88, 22), (96, 20), (94, 48), (84, 42)]),  # ear
                                           ellipse(123, 36, 4, 3)]),  # nose
                    (white, [ellipse(102, 28, 3, 3)]), ((0, 0, 0), [ellipse(103, 28, 1.6, 1.6)])]


def cat():
    grey, dark, green = (90, 90, 100), (40, 40, 48), (120, 200, 60)
    body = [ellipse(44, 66, 22, 24), ellipse(46, 34, 15, 14),  # sitting body, head
            polygon([(33, 26), (34, 8), (44, 22)]), polygon([(48, 22), (58, 8), (60, 28)]),  # ears
            stroke([(62, 84), (80, 84), (86, 70), (84, 56)], 6),  # tail round the side
            ellipse(34, 88, 8, 5), ellipse(54, 88, 8, 5)]  # paws
    return 96, 96, [(grey, body), (dark, [polygon([(36, 22), (36, 13), (42, 21)]), polygon([(50, 21), (56, 13), (57, 24)])]),
                   (green, [ellipse(40, 32, 3, 2.5), ellipse(53, 32, 3, 2.5)]),
                   ((0, 0, 0), [ellipse(40, 32, 1, 2.2), ellipse(53, 32, 1, 2.2)]),
                   ((230, 120, 140), [polygon([(45, 38), (49, 38), (47, 41)])])]


def rabbit():
    fur, pink, white = (185, 170, 150), (235, 160, 170), (250, 250, 250)
    body = [ellipse(44, 62, 26, 20), ellipse(72, 44, 14, 12),  # body, head
            ellipse(66, 20, 5, 16, -15), ellipse(78, 20, 5, 16, 15),  # ears
            ellipse(30, 78, 14, 6), ellipse(60, 80, 6, 5)]  # hind leg, fore paw
    return 96, 96, [(fur, body), (white, [ellipse(18, 56, 7, 7)]),  # the tail
                   (pink, [ellipse(66, 22, 2, 11, -15), ellipse(78, 22, 2, 11, 15), ellipse(85, 46, 2, 1.6)]),
                   ((0, 0, 0), [ellipse(76, 41, 2, 2)])]


if __name__ == "__main__":
    here = os.path.dirname(os.path.abspath(__file__))
    for name, make in (("dog", dog), ("cat", cat), ("rabbit", rabbit)):
        w, h, layers = make()
        write_png(os.path.join(here, name + ".png"), w, h, render(w, h, layers))
        print(os.path.join(here, name + ".png"))
