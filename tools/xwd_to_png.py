"""Converts the screen that Xvfb keeps in a file (`Xvfb -fbdir DIR` writes DIR/Xvfb_screen0, in
XWD format) to a PNG: the way to see what a GPU program drew on a virtual screen whose front
buffer it cannot read back. Standard library and NumPy only.

    python3 tools/xwd_to_png.py DIR/Xvfb_screen0 OUTPUT.png
"""
import pathlib
import struct
import sys
import zlib

import numpy as np


def read_xwd(path):
    """(height, width, 3) uint8 RGB of a 24/32-bit TrueColor XWD file."""
    data = pathlib.Path(path).read_bytes()
    fields = struct.unpack(">25I", data[:100])
    header_size, version, width, height = fields[0], fields[1], fields[4], fields[5]
    bits_per_pixel, bytes_per_line, colormap_entries = fields[11], fields[12], fields[19]
    byte_order = fields[7]  # 0: LSB first
    if version != 7 or bits_per_pixel != 32:
        raise ValueError(f"{path}: XWD version {version} with {bits_per_pixel} bits per pixel is not handled")
    start = header_size + 12 * colormap_entries
    rows = np.frombuffer(data, dtype=np.uint8, count=height * bytes_per_line, offset=start)
    pixels = rows.reshape(height, bytes_per_line)[:, :width * 4].reshape(height, width, 4)
    return pixels[:, :, [2, 1, 0]] if byte_order == 0 else pixels[:, :, [1, 2, 3]]


def write_png(path, rgb):
    height, width, _ = rgb.shape
    raw = b"".join(b"\x00" + rgb[row].tobytes() for row in range(height))

    def chunk(kind, payload):
        return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload))

    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    partial = pathlib.Path(str(path) + ".partial")
    partial.write_bytes(png)
    partial.replace(path)


if __name__ == "__main__":
    write_png(sys.argv[2], read_xwd(sys.argv[1]))
