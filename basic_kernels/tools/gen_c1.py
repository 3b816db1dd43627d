#!/usr/bin/env python3
"""Writes the body of the GAP8 block kernel of basic_kernels/src/conv_c1.c (conv 5x5/2, one
input channel, fused 2x2/2 max-pool): 2 output channels x 2 conv rows x 4 pixels per block,
i.e. 2 x 2 pooled outputs: the header conv_c1_gap8.h with the C macros conv_c1.c uses.

Usage: gen_c1.py OUT.h (the build runs it: basic_kernels/src/CMakeLists.txt).

Layout (see conv_c1.c): X[group][pair-row][24 int16], group = 8 padded columns; an entry is
8 V words (row 2pr, row 2pr+1 of one column) then 4 H words (two columns of row 2pr). a0
points at the block's group (pair-row 2r), a1 at the next group. Weights of the channel
pair at a2, 26 words: per V pair-row i (0, 1): even taps ch0 (3), ch1 (3), odd taps ch0 (2),
ch1 (2); then the H taps (row 4) ch0 (3), ch1 (3).

Registers: 16 sums s0-s11 a4-a7, weights t0-t5, input words t6 / ra, out pointer a3.
Checks that no instruction uses the register loaded by the instruction just before it.
"""

import sys

ACC = ["s%d" % i for i in range(12)] + ["a4", "a5", "a6", "a7"]
W = ["t0", "t1", "t2", "t3", "t4", "t5"]
X = ["t6", "ra"]
ENTRY = 48  # bytes per (group, pair-row)


def acc(rho, c, p):
    return ACC[rho * 8 + c * 4 + p]


def v_addr(d, m):
    return ("a0", ENTRY * d + 4 * m) if m < 8 else ("a1", ENTRY * d + 4 * (m - 8))


def h_addr(d, m):
    return ("a0", ENTRY * d + 32 + 4 * m) if m < 4 else ("a1", ENTRY * d + 32 + 4 * (m - 4))


def part(out, wbase, nj, cols):
    """cols: list of ((reg, off), [(acc, j), ...]) in stream order; nj weights per channel."""
    for c in range(2):
        for j in range(nj):
            out.append(("lw", W[c * nj + j], "a2", 4 * (wbase + c * nj + j)))
    out.append(("lw", X[0]) + cols[0][0])
    for i, (_, users) in enumerate(cols):
        if i + 1 < len(cols):
            out.append(("lw", X[(i + 1) % 2]) + cols[i + 1][0])
        for a, j in users:
            for c in range(2):
                out.append(("sdot", a[c], X[i % 2], W[c * nj + j]))


def compute():
    out = []
    for i in range(2):  # V pair-rows of the window
        for par in range(2):
            nj = 3 if par == 0 else 2
            cols = []
            for rho in range(2):
                for m in range(par, 11, 2):
                    users = []
                    for p in range(4):
                        t = m - 2 * p
                        if 0 <= t <= 4 and t % 2 == par:
                            users.append(((acc(rho, 0, p), acc(rho, 1, p)), t // 2))
                    cols.append((v_addr(rho + i, m), users))
            part(out, i * 10 + (0 if par == 0 else 6), nj, cols)
    cols = []
    for rho in range(2):  # H: window row 4 = pair-row 2 of the output row
        for m in range(6):
            users = [((acc(rho, 0, p), acc(rho, 1, p)), m - p) for p in range(4) if 0 <= m - p <= 2]
            cols.append((h_addr(rho + 2, m), users))
    part(out, 20, 3, cols)
    return out


def init():
    """Sums of the next block from the channels' biases ((b << N) + rounding, on the stack)."""
    out = [("lw", "t0", "sp", 12), ("lw", "t1", "sp", 16)]
    for rho in range(2):
        for c in range(2):
            for p in range(4):
                out.append(("mv", acc(rho, c, p), "t0" if c == 0 else "t1"))
    return out


def epilogue():
    """Pooling, shift, clip (CF: 1 p.clip, 2 p.clipu = with ReLU), stores, next group."""
    out = [("lw", "t0", "sp", 8), ("lw", "t1", "sp", 0)]  # N; channel 1 - channel 0 bytes
    res = ["t2", "t3", "t4", "t5"]
    for c in range(2):
        for q in range(2):
            r = res[c * 2 + q]
            out.append(("max", r, acc(0, c, 2 * q), acc(0, c, 2 * q + 1)))
            out.append(("max", "t6", acc(1, c, 2 * q), acc(1, c, 2 * q + 1)))
            out.append(("max", r, r, "t6"))
            out.append(("sra", r, r, "t0"))
            out.append(("clip", r, r))
    out += [("sh", "t2", "a3", 0), ("sh", "t3", "a3", 2), ("add", "ra", "a3", "t1"),
            ("sh", "t4", "ra", 0), ("sh", "t5", "ra", 2), ("addi", "a3", "a3", 4),
            ("lw", "t2", "sp", 4), ("mv", "a0", "a1"), ("add", "a1", "a1", "t2")]
    return out


def fmt(ins):
    op = ins[0]
    if op in ("lw", "sh"):
        return "%s %s, %d(%s)" % (op, ins[1], ins[3], ins[2])
    if op == "sdot":
        return ".insn r 0x57, 0, 0x5C, %s, %s, %s" % ins[1:]
    if op == "max":
        return ".insn r 0x33, 6, 0x02, %s, %s, %s" % ins[1:]
    if op == "clip":
        return '.insn i 0x33, " CF ", %s, %s, 0x150' % ins[1:]
    if op == "mv":
        return "mv %s, %s" % ins[1:]
    if op in ("sra", "add"):
        return "%s %s, %s, %s" % ins
    if op == "addi":
        return "addi %s, %s, %d" % ins[1:]
    raise ValueError(ins)


def reads(ins):
    op = ins[0]
    if op == "lw":
        return [ins[2]]
    if op == "sh":
        return [ins[1], ins[2]]
    if op in ("mv", "clip"):
        return [ins[2]]
    if op == "addi":
        return [ins[2]]
    if op == "sdot":
        return list(ins[1:])
    return list(ins[2:])


def text():
    body = init() + compute() + epilogue()
    for prev, cur in zip(body, body[1:]):
        if prev[0] == "lw" and prev[1] in reads(cur):
            raise SystemExit("load-use stall: %s / %s" % (fmt(prev), fmt(cur)))
    n_sdot = sum(1 for i in body if i[0] == "sdot")
    head = ["/* Generated at build time by basic_kernels/tools/gen_c1.py; do not edit. */",
            "/* %d instructions per block, %d of them pv.sdotsp.h (400 MAC); CF = funct3 of the"
            % (len(body), n_sdot),
            " * clip (1 p.clip, 2 p.clipu). */",
            "#ifndef BK_CONV_C1_GAP8_H", "#define BK_CONV_C1_GAP8_H", "",
            "#define C1_BODY_LEN %d" % len(body)]
    # Laid out as clang-format lays out a macro: a string that the CF argument splits takes
    # two lines, the backslashes line up after the longest line.
    lines = ["#define C1_BODY(CF)"]
    for i in body:
        text = '  "%s\\n"' % fmt(i)
        if '" CF "' in text:
            a, b = text.split('" CF "')
            lines += [a + '" CF', '  "' + b]
        else:
            lines.append(text)
    width = max(len(line) for line in lines) + 1
    lines = [line.ljust(width) + "\\" for line in lines[:-1]] + lines[-1:]
    return "\n".join(head + lines + ["", "#endif /* BK_CONV_C1_GAP8_H */"]) + "\n"


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit("usage: gen_c1.py OUT.h")
    with open(sys.argv[1], "w") as f:
        f.write(text())
