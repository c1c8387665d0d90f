"""A small, independent reader of Pulseq 1.4 files, enough for gradient-only
sequences: sections, definitions, blocks, gradient events ([GRADIENTS] with
time shapes, [TRAP]), shapes (compressed or not) and the MD5 signature.
It shares no code with the writer, so a test that reads a file back with it
checks the file against the specification, not against the writer."""

import hashlib

GAMMA_HZ_PER_T = 42.576e6


class PulseqFile:
    def __init__(self, path):
        with open(path, "rb") as f:
            raw = f.read()
        marker = raw.find(b"\n[SIGNATURE]")
        # The newline before [SIGNATURE] belongs to the signature.
        self.signed_part = raw[:marker] if marker >= 0 else raw
        self.sections = {}
        name = None
        for line in raw.decode("utf-8").splitlines():
            line = line.strip()
            if not line or line.startswith("#"):
                continue
            if line.startswith("[") and line.endswith("]"):
                name = line[1:-1]
                self.sections[name] = []
            elif name is not None:
                self.sections[name].append(line)
        self.version = tuple(int(row.split()[1]) for row in self.sections["VERSION"])
        self.definitions = {}
        for row in self.sections.get("DEFINITIONS", []):
            key, _, value = row.partition(" ")
            self.definitions[key] = value.strip()
        self.signature = dict(row.split(None, 1) for row in self.sections.get("SIGNATURE", []))
        self.shapes = self._shapes()
        self.gradients = {}
        for row in self.sections.get("GRADIENTS", []):
            gid, amplitude, amp_shape, time_shape, delay = row.split()
            self.gradients[int(gid)] = ("arbitrary", float(amplitude), int(amp_shape),
                                        int(time_shape), float(delay))
        for row in self.sections.get("TRAP", []):
            gid, amplitude, rise, flat, fall, delay = row.split()
            self.gradients[int(gid)] = ("trap", float(amplitude), float(rise), float(flat),
                                        float(fall), float(delay))
        self.blocks = [[int(v) for v in row.split()] for row in self.sections["BLOCKS"]]

    def signature_valid(self):
        return (self.signature.get("Type") == "md5" and
                self.signature.get("Hash") == hashlib.md5(self.signed_part).hexdigest())

    def _shapes(self):
        shapes, rows = {}, self.sections.get("SHAPES", [])
        n = 0
        while n < len(rows):
            shape_id = int(rows[n].split()[1])
            count = int(rows[n + 1].split()[1])
            n += 2
            data = []
            while n < len(rows) and not rows[n].startswith("shape_id"):
                data.append(float(rows[n]))
                n += 1
            shapes[shape_id] = data if len(data) == count else _decompress(data, count)
        return shapes

    def waveform(self):
        """Breakpoints (time_s, [gx, gy, gz] in T/m) of the gradient-only
        sequence, joined over the blocks."""
        raster = float(self.definitions["GradientRasterTime"])
        block_raster = float(self.definitions["BlockDurationRaster"])
        times, values = [0.0], [[0.0, 0.0, 0.0]]
        start = 0.0
        for block in self.blocks:
            duration = block[1] * block_raster
            events = block[3:6]
            knots = {start, start + duration}
            per_axis = []
            for gid in events:
                per_axis.append(self._event(gid, start, raster))
                knots.update(t for t, _ in per_axis[-1])
            for t in sorted(knots):
                g = [_interpolate(axis, t) for axis in per_axis]
                if abs(t - times[-1]) < 1e-12:
                    values[-1] = g if t > start else values[-1]
                else:
                    times.append(t)
                    values.append(g)
            start += duration
        return times, values

    def _event(self, gid, start, raster):
        if gid == 0:
            return []
        event = self.gradients[gid]
        if event[0] == "trap":
            _, amplitude, rise, flat, fall, delay = event
            t0 = start + delay * 1e-6
            points = [(t0, 0.0), (t0 + rise * 1e-6, amplitude),
                      (t0 + (rise + flat) * 1e-6, amplitude), (t0 + (rise + flat + fall) * 1e-6, 0.0)]
        else:
            _, amplitude, amp_shape, time_shape, delay = event
            samples = self.shapes[amp_shape]
            if time_shape:
                ticks = [u * raster for u in self.shapes[time_shape]]
            else:
                ticks = [(k + 0.5) * raster for k in range(len(samples))]
            t0 = start + delay * 1e-6
            points = [(t0 + tick, amplitude * s) for tick, s in zip(ticks, samples)]
        return [(t, g / GAMMA_HZ_PER_T) for t, g in points]


def _interpolate(points, t):
    if not points or t < points[0][0] - 1e-12 or t > points[-1][0] + 1e-12:
        return 0.0
    for (t0, g0), (t1, g1) in zip(points, points[1:]):
        if t0 - 1e-12 <= t <= t1 + 1e-12:
            return g0 if t1 == t0 else g0 + (g1 - g0) * (t - t0) / (t1 - t0)
    return points[-1][1]


def _decompress(data, count):
    """Pulseq shape compression: run-length coded derivative, where a value
    written twice is followed by the number of further repetitions."""
    derivative, n = [], 0
    while n < len(data):
        if n + 2 < len(data) and data[n] == data[n + 1]:
            derivative.extend([data[n]] * (int(data[n + 2]) + 2))
            n += 3
        else:
            derivative.append(data[n])
            n += 1
    values, total = [], 0.0
    for d in derivative[:count]:
        total += d
        values.append(total)
    return values
