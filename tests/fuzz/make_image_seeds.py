#!/usr/bin/env python3
"""Writes the EXIF and XMP seed files of tests/fuzz/corpus/{exif,xmp}/ (a few hundred bytes
each): a tiny JPEG (any baseline JPEG; give its path) with EXIF (GPS, focal length, make/model,
time) and XMP (DJI, Parrot, Camera schema) APP1 segments, an EXIF-only TIFF, and XMP sidecars.
Usage: make_image_seeds.py TINY.jpg   (e.g. gdal_translate -of JPEG -ot Byte g.asc TINY.jpg)"""
import os
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
ASCII, SHORT, LONG, RATIONAL, BYTE, SRATIONAL = 2, 3, 4, 5, 1, 10


def rat(v, den=10000):
    return (int(round(v * den)), den)


def ifd_bytes(entries, base, next_ifd=0):
    """entries: list of (tag, type, values); returns the IFD with its data area at `base`."""
    entries = sorted(entries)
    n = len(entries)
    data_off = base + 2 + 12 * n + 4
    head, data = struct.pack('<H', n), b''
    for tag, typ, vals in entries:
        if typ == ASCII:
            raw = vals.encode() + b'\0'
            count = len(raw)
        elif typ in (RATIONAL, SRATIONAL):
            fmt = '<II' if typ == RATIONAL else '<ii'
            raw = b''.join(struct.pack(fmt, *r) for r in vals)
            count = len(vals)
        elif typ == SHORT:
            raw = b''.join(struct.pack('<H', v) for v in vals)
            count = len(vals)
        elif typ == LONG:
            raw = b''.join(struct.pack('<I', v) for v in vals)
            count = len(vals)
        else:
            raw = bytes(vals)
            count = len(vals)
        if len(raw) <= 4:
            head += struct.pack('<HHI', tag, typ, count) + raw.ljust(4, b'\0')
        else:
            head += struct.pack('<HHII', tag, typ, count, data_off + len(data))
            data += raw + (b'\0' if len(raw) % 2 else b'')
    return head + struct.pack('<I', next_ifd) + data


def tiff_exif(ifd0, exif, gps, extra_ifd0=()):
    """A little-endian TIFF structure: IFD0 -> Exif IFD, GPS IFD (offsets from the TIFF start)."""
    # Lay out: header(8) | IFD0 | Exif | GPS; sizes fixed by a first pass with zero pointers.
    def build(exif_off, gps_off):
        e0 = list(ifd0) + list(extra_ifd0)
        if exif is not None:
            e0.append((0x8769, LONG, [exif_off]))
        if gps is not None:
            e0.append((0x8825, LONG, [gps_off]))
        b0 = ifd_bytes(e0, 8)
        be = ifd_bytes(exif or [], 8 + len(b0)) if exif is not None else b''
        bg = ifd_bytes(gps or [], 8 + len(b0) + len(be)) if gps is not None else b''
        return b0, be, bg
    b0, be, bg = build(0, 0)
    b0, be, bg = build(8 + len(b0), 8 + len(b0) + len(be))
    return b'II*\0' + struct.pack('<I', 8) + b0 + be + bg


def app1(payload):
    return b'\xff\xe1' + struct.pack('>H', len(payload) + 2) + payload


def jpeg_with(tiny, segments):
    assert tiny[:2] == b'\xff\xd8'
    return tiny[:2] + b''.join(segments) + tiny[2:]


def xmp_packet(attrs, ns):
    a = ' '.join(f'{k}="{v}"' for k, v in attrs.items())
    x = ' '.join(f'xmlns:{p}="{u}"' for p, u in ns.items())
    return ('<?xpacket begin="\ufeff" id="W5M0MpCehiHzreSzNTczkc9d"?>'
            '<x:xmpmeta xmlns:x="adobe:ns:meta/"><rdf:RDF '
            'xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#">'
            f'<rdf:Description rdf:about="" {x} {a}/></rdf:RDF></x:xmpmeta>'
            '<?xpacket end="w"?>').encode()


def xmp_app1(packet):
    return app1(b'http://ns.adobe.com/xap/1.0/\0' + packet)


DJI = {'drone-dji': 'http://www.dji.com/drone-dji/1.0/'}
PARROT = {'drone-parrot': 'http://www.parrot.com/drone-parrot/1.0/'}
CAMERA = {'Camera': 'http://pix4d.com/camera/1.0/'}


def main():
    tiny = open(sys.argv[1], 'rb').read()
    exif_dir, xmp_dir = os.path.join(HERE, 'corpus', 'exif'), os.path.join(HERE, 'corpus', 'xmp')
    os.makedirs(exif_dir, exist_ok=True)
    os.makedirs(xmp_dir, exist_ok=True)
    ifd0 = [(0x010F, ASCII, 'DJI'), (0x0110, ASCII, 'FC6310R')]
    photo = [(0x920A, RATIONAL, [rat(8.8)]), (0xA20E, RATIONAL, [rat(3648.0 / 1.32)]),
             (0xA210, SHORT, [3]), (0xA405, SHORT, [24]), (0xA002, LONG, [5472]),
             (0xA003, LONG, [3648]), (0x9003, ASCII, '2024:05:01 10:11:12'),
             (0x9291, ASCII, '345')]
    gps = [(0x0001, ASCII, 'N'), (0x0002, RATIONAL, [(47, 1), (30, 1), rat(12.3456)]),
           (0x0003, ASCII, 'E'), (0x0004, RATIONAL, [(11, 1), (5, 1), rat(6.789)]),
           (0x0005, BYTE, [0]), (0x0006, RATIONAL, [rat(612.5, 100)])]
    exif_app1 = app1(b'Exif\0\0' + tiff_exif(ifd0, photo, gps))
    seeds = {
        'seed_dji_gps_focal.jpg': jpeg_with(tiny, [exif_app1]),
        'seed_south_west_below_sea.jpg': jpeg_with(tiny, [app1(b'Exif\0\0' + tiff_exif(
            [(0x010F, ASCII, 'Parrot'), (0x0110, ASCII, 'ANAFI')], [(0x920A, RATIONAL, [(4, 0)])],
            [(0x0001, ASCII, 'S'), (0x0002, RATIONAL, [(33, 1), (52, 1), (0, 0)]),
             (0x0003, ASCII, 'W'), (0x0004, RATIONAL, [(70, 1), (40, 1), rat(1.5)]),
             (0x0005, BYTE, [1]), (0x0006, RATIONAL, [(15, 10)])]))]),
        'seed_no_gps.jpg': jpeg_with(tiny, [app1(b'Exif\0\0' + tiff_exif(
            [(0x010F, ASCII, 'SONY'), (0x0110, ASCII, 'ILCE-7RM4')],
            [(0x920A, RATIONAL, [(35, 1)]), (0xA405, SHORT, [35])], None))]),
        'seed_plain.jpg': tiny,
    }
    # An EXIF TIFF: 2 x 2 bytes of image data after the header.
    strip = [(0x0100, SHORT, [2]), (0x0101, SHORT, [2]), (0x0102, SHORT, [8]),
             (0x0103, SHORT, [1]), (0x0106, SHORT, [1]), (0x0111, LONG, [4]),
             (0x0115, SHORT, [1]), (0x0116, SHORT, [2]), (0x0117, LONG, [4])]
    tif = bytearray(tiff_exif(ifd0 + strip, photo, gps))
    seeds['seed_exif.tif'] = bytes(tif[:4]) + bytes(tif[4:])
    for name, data in seeds.items():
        open(os.path.join(exif_dir, name), 'wb').write(data)

    dji = xmp_packet({'drone-dji:GimbalYawDegree': '+12.30', 'drone-dji:GimbalPitchDegree': '-90.00',
                      'drone-dji:GimbalRollDegree': '+0.00', 'drone-dji:FlightYawDegree': '+11.90',
                      'drone-dji:FlightPitchDegree': '+1.20', 'drone-dji:FlightRollDegree': '-0.40'}, DJI)
    flight = xmp_packet({'drone-dji:FlightYawDegree': '-170.5', 'drone-dji:FlightPitchDegree': '2',
                         'drone-dji:FlightRollDegree': '1'}, DJI)
    parrot = xmp_packet({'drone-parrot:CameraYawDegree': '45.0', 'drone-parrot:CameraPitchDegree': '-89.5',
                         'drone-parrot:CameraRollDegree': '0.2'}, PARROT)
    camera = xmp_packet({'Camera:Yaw': '181.0', 'Camera:Pitch': '0.5', 'Camera:Roll': '-0.5'}, CAMERA)
    partial = xmp_packet({'drone-dji:GimbalYawDegree': 'nan', 'drone-dji:GimbalPitchDegree': '1e400'}, DJI)
    xmps = {
        'seed_dji.jpg': jpeg_with(tiny, [exif_app1, xmp_app1(dji)]),
        'seed_dji_flight_only.jpg': jpeg_with(tiny, [xmp_app1(flight)]),
        'seed_parrot.jpg': jpeg_with(tiny, [xmp_app1(parrot)]),
        'seed_camera_sensefly.jpg': jpeg_with(tiny, [app1(b'Exif\0\0' + tiff_exif(
            [(0x010F, ASCII, 'senseFly')], None, None)), xmp_app1(camera)]),
        'seed_partial_bad.jpg': jpeg_with(tiny, [xmp_app1(partial)]),
        'seed_sidecar.xmp': camera,
        'seed_sidecar_dji.xmp': dji,
    }
    for name, data in xmps.items():
        open(os.path.join(xmp_dir, name), 'wb').write(data)


if __name__ == '__main__':
    main()
