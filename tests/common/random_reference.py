#!/usr/bin/env python3
"""Reference draws of hexbench's RandomStream (common/random.h), computed from the formulas with
Python's integers and math module, independently of any C++ library.

Run:  python3 tests/common/random_reference.py > tests/common/random_reference.txt
Each line: seed stream kind index value, with the value as a C99 hex float (exact) for bits and
uniform numbers and as a repr decimal for normal ones; "truncated" draws are normal ones
truncated to [-0.5, 1] standard deviations.
"""
import math

MASK = (1 << 64) - 1
GOLDEN = 0x9E3779B97F4A7C15


def mix(z):
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK
    return z ^ (z >> 31)


class Stream:
    def __init__(self, seed, stream):
        self.state = mix(seed) ^ mix((stream + GOLDEN) & MASK)
        self.spare = None

    def bits(self):
        self.state = (self.state + GOLDEN) & MASK
        return mix(self.state)

    def uniform(self):
        return (self.bits() >> 11) * 2.0 ** -53

    def normal(self):
        if self.spare is not None:
            value, self.spare = self.spare, None
            return value
        u1 = ((self.bits() >> 11) + 1) * 2.0 ** -53
        u2 = self.uniform()
        r = math.sqrt(-2.0 * math.log(u1))
        self.spare = r * math.sin(2.0 * math.pi * u2)
        return r * math.cos(2.0 * math.pi * u2)


    def truncated_normal(self, lower, upper):
        while True:
            z = self.normal()
            if lower <= z <= upper:
                return z


def main():
    for seed, stream in [(0, 0), (1, 0), (20261214, 7), (2**64 - 1, 2**63)]:
        s = Stream(seed, stream)
        for k in range(4):
            print(seed, stream, "bits", k, "0x%016x" % s.bits())
        s = Stream(seed, stream)
        for k in range(4):
            print(seed, stream, "uniform", k, s.uniform().hex())
        s = Stream(seed, stream)
        for k in range(6):
            print(seed, stream, "normal", k, repr(s.normal()))
        s = Stream(seed, stream)
        for k in range(4):
            print(seed, stream, "truncated", k, repr(s.truncated_normal(-0.5, 1.0)))


if __name__ == "__main__":
    main()
