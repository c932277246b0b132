#!/usr/bin/env python3
"""Seeds of fuzz_dds_messages: per topic type (the first byte, in the order of
idl/tweezers.idl), a little-endian CDR encapsulation followed by zeros (every number 0,
every string and sequence empty: a valid default sample of each type but Frame), one short
and one big-endian payload, and an empty payload."""
import os

TYPES = ["Trace", "Frame", "ImagePoint", "Features", "JointState", "JointCommand",
         "ServoStatus", "Vec3", "GroundTruth", "TopicHealth", "Counter", "Diagnostics",
         "TrialControl", "EStop"]
CDR_LE = b"\x00\x01\x00\x00"
CDR_BE = b"\x00\x00\x00\x00"
here = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")


def main():
    os.makedirs(here, exist_ok=True)
    for i, name in enumerate(TYPES):
        seeds = {"zeros": CDR_LE + bytes(768), "short": CDR_LE + bytes(8),
                 "be": CDR_BE + bytes(768), "empty": b""}
        for kind, payload in seeds.items():
            with open(os.path.join(here, f"{name}_{kind}"), "wb") as f:
                f.write(bytes([i]) + payload)


if __name__ == "__main__":
    main()
