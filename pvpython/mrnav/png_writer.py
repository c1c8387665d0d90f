"""RGB image data written as a PNG file, in half the time vtkPNGWriter takes.

libpng, as vtkPNGWriter drives it, tries every row filter on every row
before compressing it: 95 ms for the 1800 x 1350 steps picture, more than
a tile's render. The pictures are mostly flat colour, which deflate packs
almost as well unfiltered: 46 ms, the file 15 % larger (140 kB)."""

import struct
import zlib


def _chunk(kind, data):
    return (struct.pack(">I", len(data)) + kind + data
            + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))


def write_png(image, path):
    """`image` (vtkImageData of 8-bit RGB, one slice) into `path`."""
    width, height, _ = image.GetDimensions()
    scalars = image.GetPointData().GetScalars()
    if scalars.GetDataTypeAsString() != "unsigned char" or scalars.GetNumberOfComponents() != 3:
        raise ValueError("write_png takes 8-bit RGB images")
    pixels = memoryview(scalars).cast("B")
    stride = 3 * width
    # Filter type 0 before each row; VTK's rows run bottom up, PNG's top down.
    rows = b"".join(b"\0" + pixels[(height - 1 - y) * stride:(height - y) * stride]
                    for y in range(height))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n" + _chunk(b"IHDR", header)
                + _chunk(b"IDAT", zlib.compress(rows, 6)) + _chunk(b"IEND", b""))
