#!/usr/bin/python3
"""canmatrix as the peer of handgrid's CAN codec: it reads config/handgrid.dbc, decodes the
frames the C++ encoder wrote and compares every signal with the state they came from, and it
encodes the controller's command frames for the C++ decoder to read.

  can_dbc_peer.py decode DBC FRAMES        FRAMES: lines 'frame BASE ID DATA NAME=VALUE...'
  can_dbc_peer.py encode-commands DBC OUT  OUT: lines 'command ID DATA KIND VALUE'

Identifiers in the DBC are for id_base 0x100; a frame sent with another base is looked up at
ID - (BASE - 0x100), the rule the DBC's file comment gives. Exits 1 on any mismatch."""
import decimal
import sys

import canmatrix
import canmatrix.formats

DBC_ID_BASE = 0x100

# (message, {signal: physical value}, ControllerCommand kind, value) for encode-commands; the
# expected kind and value are the DBC's meaning of the signals, written out by hand.
COMMANDS = [
    ("HG_CmdTracking", {"TrackingEnable": 1}, "set_tracking", 1),
    ("HG_CmdTracking", {"TrackingEnable": 0}, "set_tracking", 0),
    ("HG_CmdResetSteps", {"ResetSteps": 1}, "reset_steps", 0),
    ("HG_CmdResetSteps", {"ResetSteps": 0}, "no_op", 0),
    ("HG_CmdSelectModel", {"SelectTaskModel": 5}, "select_task_model", 5),
    ("HG_CmdSelectModel", {"SelectTaskModel": 255}, "select_task_model", 255),
    ("HG_CmdHeartbeat", {"HeartbeatCounter": 4660}, "heartbeat", 4660),
    ("HG_CmdHeartbeat", {"HeartbeatCounter": 65535}, "heartbeat", 65535),
]


def load(path):
    matrices = canmatrix.formats.loadp(path)
    if len(matrices) != 1:
        sys.exit(f"{path}: expected one CAN matrix, found {len(matrices)}")
    return next(iter(matrices.values()))


def decode(db, frames_path):
    failures = 0
    frames = 0
    signals = 0
    with open(frames_path, encoding="ascii") as lines:
        for number, line in enumerate(lines, 1):
            fields = line.split()
            if not fields or fields[0] != "frame":
                continue
            base, can_id, data = int(fields[1], 16), int(fields[2], 16), bytes.fromhex(fields[3])
            expected = dict(f.split("=", 1) for f in fields[4:])
            frame = db.frame_by_id(canmatrix.ArbitrationId(can_id - (base - DBC_ID_BASE)))
            where = f"{frames_path}:{number} id 0x{can_id:03X}"
            if frame is None:
                print(f"{where}: no message in the DBC")
                failures += 1
                continue
            if len(data) != frame.size:
                print(f"{where}: {len(data)} bytes, the DBC's {frame.name} has {frame.size}")
                failures += 1
            decoded = frame.decode(bytearray(data))
            if set(decoded) != set(expected):
                print(f"{where}: {frame.name} signals {sorted(decoded)} != checked {sorted(expected)}")
                failures += 1
            for name, value in expected.items():
                if name not in decoded:
                    continue
                got = decoded[name]
                tolerance = got.signal.factor / 2 + decimal.Decimal("1e-9")
                if abs(got.phys_value - decimal.Decimal(value)) > tolerance:
                    print(f"{where}: {frame.name}.{name} decodes to {got.phys_value} "
                          f"{got.signal.unit}, the state says {value}")
                    failures += 1
                signals += 1
            frames += 1
    print(f"checked {signals} signals in {frames} frames, {failures} mismatches")
    return 1 if failures else 0


def encode_commands(db, out_path):
    with open(out_path, "w", encoding="ascii") as out:
        for message, values, kind, value in COMMANDS:
            frame = db.frame_by_name(message)
            raw = {name: frame.signal_by_name(name).phys2raw(decimal.Decimal(v))
                   for name, v in values.items()}
            data = frame.encode(raw)
            out.write(f"command {frame.arbitration_id.id:03X} {bytes(data).hex()} {kind} {value}\n")
    print(f"wrote {len(COMMANDS)} command frames")
    return 0


def main():
    if len(sys.argv) != 4 or sys.argv[1] not in ("decode", "encode-commands"):
        sys.exit(__doc__)
    db = load(sys.argv[2])
    if sys.argv[1] == "decode":
        return decode(db, sys.argv[3])
    return encode_commands(db, sys.argv[3])


if __name__ == "__main__":
    sys.exit(main())
