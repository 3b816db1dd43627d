#!/usr/bin/env python3
"""Generates basic_kernels/src/conv_chw2_gap8.h: the GAP8 inner kernels of the
per_input_channel convolution path (conv_chw2.c), one per (k, stride, pixels).

Each kernel computes P consecutive output pixels of one output row for one output channel
over all input channels of the call (a hardware loop over channels). Per channel and window
row it loads the row's weight words, then the row's input words once (each input word is
shared by the pixels whose windows overlap it), issuing pv.sdotsp.h per (pixel, word) and
placing every load at least one instruction before its first use (RI5CY load-use stall).
After the k rows, the 2-instruction state update (p.clipr to 16+N bits, then p.insertr of
the rounding bit pattern 10..0 into the low N bits) runs on each pixel. Loop bodies use no
compressed instructions, so the hardware-loop end offset is a constant.

3x3 run kernels (bk__chw2v_run*, whole functions in asm, several runs per call) take two
views of the tile: V, words of vertically adjacent pairs
(rows 2r, 2r+1) one per column, and H, the plain rows. Two window rows are 3 pv.sdotsp.h
over V columns with weights (w[a][kx], w[a+1][kx]); the third row is 2 over H words with
the even form (w0,w1)(w2,0) or the odd form (0,w0)(w1,w2): 5 dot products for 9 MAC instead
of 6. The caller picks which rows are the pair (output row parity) through the weights.

Usage: gen_chw2.py OUT.h (the build runs it: basic_kernels/src/CMakeLists.txt). The text is
laid out as clang-format lays out the sources (.clang-format: 100 columns), so the build needs
no formatter and the header reads like the rest of the tree.
"""

import contextlib
import io
import sys

CONFIGS = [(5, 2)]  # k=3 uses the V+H kernels below
V_STRIDES = [1, 2]
PIXELS = range(1, 9)
TEMPS = ["t0", "t1", "t2", "t3", "t4", "t5", "t6"]


WIDTH = 100  # .clang-format ColumnLimit


def comment(text):
    """A block comment, filled to WIDTH as clang-format reflows it."""
    lines, line = [], "/*"
    for word in text.split():
        if len(line) + 1 + len(word) > WIDTH:
            lines.append(line)
            line = " *"
        line += " " + word
    if len(line) + 3 > WIDTH:  # the closing " */" goes with the last word
        last = line.rsplit(" ", 1)
        lines.append(last[0])
        line = " * " + last[1]
    return lines + [line + " */"]


def fill(items, first, cont, end=""):
    """items joined by ", " in lines of at most WIDTH columns (first line prefix `first`, the
    others `cont`), `end` after the last item: clang-format's bin-packing of a list."""
    lines, line = [], first
    for i, item in enumerate(items):
        piece = item + ("," if i + 1 < len(items) else end)
        if line not in (first, cont) and len(line) + 1 + len(piece) > WIDTH:
            lines.append(line)
            line = cont
        line += ("" if line in (first, cont) else " ") + piece
    return lines + [line]


def columns(items, indent):
    """Initialiser rows of equal-width columns, as many per line as fit in WIDTH (clang-format's
    layout of an array of structs); every item ends with a comma."""
    cells = [item + "," for item in items]
    for n in range(len(cells), 0, -1):
        widths = [max(len(c) for c in cells[j::n]) for j in range(n)]
        if len(indent) + sum(widths) + n - 1 <= WIDTH:
            break
    rows = [cells[i:i + n] for i in range(0, len(cells), n)]
    return [(indent + " ".join(c.ljust(widths[j]) for j, c in enumerate(row))).rstrip()
            for row in rows]


def gen(k, s, P):
    ne, no = (k + 1) // 2, (k + 2) // 2
    nr = ne + (no if s % 2 else 0)  # stored words per weight row
    # Words of one window row each pixel reads, and which weight word goes with each.
    uses = []  # per pixel: list of (input word index, weight word index)
    for j in range(P):
        if s == 2:
            base, odd = j, False
        else:
            base, odd = j // 2, j % 2 == 1
        if odd:
            uses.append([(base + i, ne + i) for i in range(no)])
        else:
            uses.append([(base + i, i) for i in range(ne)])
    nwords = 1 + max(m for u in uses for m, _ in u)
    wneeded = sorted({t for u in uses for _, t in u})
    wreg = {t: TEMPS[i] for i, t in enumerate(wneeded)}
    free_in = TEMPS[len(wneeded):]
    assert len(free_in) >= 2, (k, s, P)
    order = [(f"%[v{j}]", m, wreg[t]) for j in range(P) for (m, t) in uses[j]]

    body = []  # one instruction per entry, as asm text

    for r in range(k):
        # Weight words of this row (skipping those no pixel uses).
        for t in wneeded:
            nxt = [u for u in wneeded if u > t]
            inc = 4 * ((nxt[0] if nxt else nr + wneeded[0]) - t)
            body.append(f".insn i 0x0b, 2, {wreg[t]}, %[w], {inc}")  # p.lw rd, inc(w!)
        jump = "%[rowj]" if r < k - 1 else "%[chanj]"
        issue(body, nwords, order, "%[x]", jump, free_in)
    for j in range(P):
        body.append(f".insn r 0x33, 5, 0x0A, %[v{j}], %[v{j}], %[bound]")  # p.clipr
        body.append(f".insn r 0x33, 2, 0x40, %[v{j}], %[rnd], %[ins]")  # p.insertr
    stalls = count_stalls(body)
    name = f"chw2_k{k}s{s}p{P}"
    out = []
    out += comment(f"k={k} stride={s}, {P} pixel(s): {len(body)} instructions per input channel, "
                   f"{stalls} load-use stall(s), {P * k * k} MAC.")
    out.append(f"static void {name}(int32_t* t, const int16_t* x, const int16_t* w, const chw2_k_t* c) {{")
    out += [f"  int32_t v{j} = t[{j}];" for j in range(P)]
    out.append("  __asm__ volatile(")
    out.append('      ".balign 4\\n.option push\\n.option norvc\\n"')
    out.append(f'      ".insn i 0x7b, 4, x0, %[cnt], {2 * len(body)}\\n" /* lp.setup L0, cnt */')
    for ins in body:
        out.append(f'      "{ins}\\n"')
    out.append('      ".option pop\\n"')
    outs = [f'[v{j}] "+r"(v{j})' for j in range(P)] + ['[x] "+r"(x)', '[w] "+r"(w)']
    out += fill(outs, "      : ", "        ")
    out += fill([f'[{f}] "r"(c->{f})' for f in ["cnt", "rowj", "chanj", "bound", "ins", "rnd"]],
                "      : ", "        ")
    clob = ", ".join(f'"{r}"' for r in TEMPS)
    out.append(f'      : {clob}, "memory");')
    out += [f"  t[{j}] = v{j};" for j in range(P)]
    out.append("}")
    return name, nwords, wneeded[0], "\n".join(out)


def schedule(body, weights, words, uses, jump, wreg_names, temps):
    """Loads the weights, then streams the input words through the free temporaries, one
    pv.sdotsp.h per (pixel, word) use, in pixel order."""
    for i, _ in enumerate(weights):
        body.append(f".insn i 0x0b, 2, {wreg_names[i]}, %[w], 4")
    order = [(f"%[v{j}]", m, wreg_names[t]) for j in range(len(uses)) for (m, t) in uses[j]]
    issue(body, words, order, jump[0], jump[1], temps[len(weights):])


def issue(body, words, order, ptr, jump, temps, inc=4):
    """Streams `words` input words from ptr through the registers `temps`, issuing one
    pv.sdotsp.h per (accumulator, word, weight register) of `order` (accumulator None: no
    instruction, the word is only done with there). A word loads as soon as a register is
    free, which is when the word it held is past its last use; loads post-increment ptr by
    inc, the last one by the register jump instead, or by the immediate if jump is an int."""
    last_use = {m: idx for idx, (_, m, _) in enumerate(order)}
    pool = list(temps)
    reg_of, loaded = {}, 0

    def load_next():
        nonlocal loaded
        rd = pool.pop(0)
        reg_of[loaded] = rd
        if loaded == words - 1 and isinstance(jump, str):
            body.append(f".insn r 0x0b, 7, 0x10, {rd}, {ptr}, {jump}")  # p.lw rd, jump(ptr!)
        else:
            step = jump if loaded == words - 1 else inc
            body.append(f".insn i 0x0b, 2, {rd}, {ptr}, {step}")  # p.lw rd, step(ptr!)
        loaded += 1

    while pool and loaded < words:
        load_next()
    for idx, (acc, m, wreg) in enumerate(order):
        if acc is not None:
            body.append(f".insn r 0x57, 0, 0x5C, {acc}, {reg_of[m]}, {wreg}")
        if last_use[m] == idx:
            pool.append(reg_of[m])
            if loaded < words:
                load_next()


def v_body(s, P, temps=TEMPS):
    """The per-channel instructions of the V+H kernel (operands as %[name] placeholders)."""
    # V phase: pixel j reads V columns j*s + kx with weight word kx.
    v_uses = [[(j * s + kx, kx) for kx in range(3)] for j in range(P)]
    v_words = (P - 1) * s + 3
    # H phase: weight words 0,1 even form, 2,3 odd form (stride 1 only).
    h_uses = []
    for j in range(P):
        c = j * s
        if c % 2 == 0:
            h_uses.append([(c // 2, 0), (c // 2 + 1, 1)])
        else:
            h_uses.append([((c - 1) // 2, 2), ((c - 1) // 2 + 1, 3)])
    h_words = 1 + max(m for u in h_uses for m, _ in u)
    nh = 4 if s == 1 else 2
    body = []
    schedule(body, range(3), v_words, v_uses, ("%[xv]", "%[vj]"), temps[:3], temps)
    schedule(body, range(nh), h_words, h_uses, ("%[xh]", "%[hj]"), temps[:nh], temps)
    for j in range(P):
        body.append(f".insn r 0x33, 5, 0x0A, %[v{j}], %[v{j}], %[bound]")  # p.clipr
        body.append(f".insn r 0x33, 2, 0x40, %[v{j}], %[rnd], %[ins]")  # p.insertr
    return body, v_words, h_words


# Registers of the run kernels (whole functions in asm, so all 28 free registers are ours).
# In the channel loop: the states, 6 temporaries, the V, H and weight pointers, 2 jumps and
# 3 constants; the argument and output pointers wait on the stack (RUN_ARGS, RUN_DST) and
# their registers hold states too.
ROW_REGS = {"xv": "a1", "xh": "a2", "w": "a3", "vj": "s8", "hj": "s9", "bound": "s10",
            "ins": "s11", "rnd": "ra"}
ROW_TEMPS = ["t0", "t1", "t2", "t3", "t4", "t5"]
ROW_ACC = [f"s{i}" for i in range(8)] + ["t6", "a4", "a5", "a6", "a0", "a7"]
RUN_PIXELS = {1: range(1, 15), 2: range(1, 9)}
SAVES = ["ra"] + [f"s{i}" for i in range(12)]
FRAME = 4 * 16
RUN_ARGS, RUN_DST = 4 * 14, 4 * 15  # stack slots


def run_frame(name, text, off, body, planes):
    """The function around a channel loop `body`: nruns runs (hardware loop 1). planes:
    per output channel (its plane's byte offset field or None for the first, its states).
    A run loads the states from the output as T = (state << N) | 2^(N-1), runs the channel
    loop (hardware loop 0), stores T >> N and moves the V, H, weight and output pointers on
    by dv / dh / dw / ddst bytes (ddst: past its own P outputs)."""
    states = [acc for _, accs in planes for acc in accs]
    P = len(planes[0][1])
    run = [f"lw t1, {RUN_ARGS}(sp)", f"lw t0, {RUN_DST}(sp)"]
    fields = [f for f, _ in planes if f is not None]
    run += [f"lw t2, {off(f)}(t1)" for f in fields]
    run += [f"lw t3, {off('n')}(t1)", f"lw t4, {off('cnt')}(t1)"]
    run += ["add t2, t0, t2" for _ in fields]
    bases = ["t0" if field is None else "t2" for field, _ in planes]
    for (field, accs), base in zip(planes, bases):
        for j, acc in enumerate(accs):
            run.append(f"lh {acc}, {2 * j}({base})")
    run += [f"sll {acc}, {acc}, t3" for acc in states]
    run += [f"or {acc}, {acc}, ra" for acc in states]
    run.append(f".insn i 0x7b, 4, x0, t4, {2 * len(body)}")  # lp.setup L0, cnt
    run += body
    run += [f"lw t1, {RUN_ARGS}(sp)", f"lw t0, {RUN_DST}(sp)", f"lw t3, {off('n')}(t1)"]
    for field, accs in planes:
        if field is not None:
            run += [f"lw t2, {off(field)}(t1)"]
    run += [f"sra {acc}, {acc}, t3" for acc in states]
    if any(f is not None for f, _ in planes):
        run.append("add t2, t0, t2")
    for (field, accs), base in zip(planes, bases):
        for j, acc in enumerate(accs):
            run.append(f"sh {acc}, {2 * j}({base})")
    run += [f"lw t3, {off('dv')}(t1)", f"lw t4, {off('dh')}(t1)", f"lw t5, {off('dw')}(t1)",
            f"lw t6, {off('ddst')}(t1)", "add a1, a1, t3", "add a2, a2, t4", "add a3, a3, t5",
            f"addi t0, t0, {2 * P}", "add t0, t0, t6", f"sw t0, {RUN_DST}(sp)"]
    pro = [f"addi sp, sp, -{FRAME}"] + [f"sw {r}, {4 * i}(sp)" for i, r in enumerate(SAVES)]
    pro += [f"sw a0, {RUN_ARGS}(sp)", f"lw t0, {off('dst')}(a0)", f"lw a1, {off('xv')}(a0)",
            f"lw a2, {off('xh')}(a0)", f"lw a3, {off('w')}(a0)", f"lw s8, {off('vj')}(a0)",
            f"lw s9, {off('hj')}(a0)", f"lw s10, {off('bound')}(a0)",
            f"lw s11, {off('ins')}(a0)", f"sw t0, {RUN_DST}(sp)", f"lw t0, {off('nruns')}(a0)",
            f"lw ra, {off('rnd')}(a0)"]
    pro.append(f".insn i 0x7b, 4, x1, t0, {2 * len(run)}")  # lp.setup L1, nruns
    epi = [f"lw {r}, {4 * i}(sp)" for i, r in enumerate(SAVES)] + [f"addi sp, sp, {FRAME}", "ret"]
    out = comment(text.format(body=len(body), run=len(run) - len(body),
                              stalls=count_stalls(body)))
    return out, asm_function(name, pro + run + epi)


def asm_function(name, lines):
    """A whole function in a top-level asm block: its own section (for --gc-sections), no
    compressed instructions (hardware-loop offsets are counted in 4-byte instructions)."""
    out = ["__asm__("]
    out.append(f'    ".pushsection .text.{name},\\"ax\\",@progbits\\n"')
    out.append(f'    ".globl {name}\\n.type {name}, @function\\n.balign 4\\n"')
    out.append('    ".option push\\n.option norvc\\n"')
    out.append(f'    "{name}:\\n"')
    for ins in lines:
        out.append(f'    "{ins}\\n"')
    out.append('    ".option pop\\n"')
    out.append(f'    ".size {name}, .-{name}\\n"')
    out.append('    ".popsection\\n");')
    return out


# The run kernels' arguments (struct chw2v_run_t), by byte offset.
RUN_FIELDS = ["xv", "xh", "w", "dst", "nruns", "cnt", "vj", "hj", "bound", "ins", "rnd", "n",
              "dv", "dh", "dw", "ddst"]


def off1(field):
    return 4 * RUN_FIELDS.index(field)


def gen_row(s, P):
    """bk__chw2v_run_s<s>p<P>: nruns runs of P pixels of one output channel, one call.

    A run is P consecutive pixels of a row; the runs go along a row or down the rows of a
    narrow map (a column block per call). See run_frame."""
    body, _, _ = v_body(s, P, ROW_TEMPS)
    regs = dict(ROW_REGS)
    acc = ROW_ACC[:P]
    for j in range(P):
        regs[f"v{j}"] = acc[j]

    def sub(ins):
        for k, v in sorted(regs.items(), key=lambda kv: -len(kv[0])):
            ins = ins.replace(f"%[{k}]", v)
        assert "%[" not in ins, ins
        return ins
    body = [sub(i) for i in body]
    name = f"bk__chw2v_run_s{s}p{P}"
    out, fn = run_frame(name, f"k=3 stride={s}, runs of {P} pixel(s): {{body}} instructions "
                        "per input channel ({stalls} load-use stall(s)), {run} per run.",
                        off1, body, [(None, acc)])
    out.append(f"void {name}(const chw2v_run_t* r);")
    return "\n".join(out + fn)


def stream(body, words, uses, ptr, jump, temps, inc=4):
    """Streams `words` input words from ptr (see issue) through `temps`, in word order:
    every (accumulator, weight register) use of a word right after its load, the next word
    loading while the current one is in use."""
    order = [(acc, m, wreg) for m in range(words) for acc, wreg in uses.get(m) or [(None, None)]]
    issue(body, words, order, ptr, jump, temps, inc)


def load_weights(body, regs):
    """The next weight words of the pair (pointer a3, post-increment)."""
    for r in regs:
        body.append(f".insn i 0x0b, 2, {r}, a3, 4")


# The two-channel kernels' arguments (struct chw2v_run2_t), by byte offset.
RUN2_FIELDS = ["xv", "xh", "w", "dst", "nruns", "cnt", "vj", "hj", "bound", "ins", "rnd", "n",
               "dv", "dh", "dw", "ddst", "plane"]
RUN2_PMAX = 7


def off2(field):
    return 4 * RUN2_FIELDS.index(field)


def gen_run2(P):
    """bk__chw2v_run2_s2p<P>: as the run kernels, for two output channels (A, B) at once,
    stride 2: every input word loaded once serves both channels. Per input channel the V
    words are read in two passes so that at most 4 weights are live: the even words
    (kx = 0 of pixel j, kx = 2 of pixel j - 1), then the odd ones (kx = 1); then the H
    words (even form). The pair's weights are interleaved per input channel in that order:
    A's and B's V words kx = 0, 2 (A0 A2 B0 B2), kx = 1 (A1 B1), H words (A A B B)."""
    regs = ROW_ACC[:2 * P]
    accA, accB = regs[:P], regs[P:]
    body = []
    w4, st2 = ["t0", "t1", "t2", "t3"], ["t4", "t5"]
    # Even V words 0, 2, .., 2P: the last one steps back to word 1.
    load_weights(body, w4)  # A0 A2 B0 B2
    uses = {}
    for j in range(P):
        uses.setdefault(j, []).extend([(accA[j], "t0"), (accB[j], "t2")])
        uses.setdefault(j + 1, []).extend([(accA[j], "t1"), (accB[j], "t3")])
    stream(body, P + 1, uses, "a1", 4 - 8 * P, st2, inc=8)
    # Odd V words 1, 3, .., 2P - 1: the last one jumps to the next channel (vj).
    load_weights(body, ["t0", "t1"])  # A1 B1
    uses = {j: [(accA[j], "t0"), (accB[j], "t1")] for j in range(P)}
    stream(body, P, uses, "a1", "s8", ["t2", "t3", "t4", "t5"], inc=8)
    # H phase: even form (w0, w1), (w2, 0); pixel j reads H words j and j + 1.
    load_weights(body, w4)  # hA0 hA1 hB0 hB1
    uses = {}
    for j in range(P):
        for i in range(2):
            uses.setdefault(j + i, []).extend([(accA[j], w4[i]), (accB[j], w4[2 + i])])
    stream(body, P + 1, uses, "a2", "s9", st2)
    for acc in accA + accB:
        body.append(f".insn r 0x33, 5, 0x0A, {acc}, {acc}, s10")  # p.clipr
        body.append(f".insn r 0x33, 2, 0x40, {acc}, ra, s11")  # p.insertr
    name = f"bk__chw2v_run2_s2p{P}"
    out, fn = run_frame(name, f"k=3 stride=2, two output channels, runs of {P} pixel(s): "
                        "{body} instructions per input channel ({stalls} load-use stall(s), "
                        f"{2 * P * 9} MAC), {{run}} per run.", off2, body,
                        [(None, accA), ("plane", accB)])
    out.append(f"void {name}(const chw2v_run2_t* r);")
    return "\n".join(out + fn)


def count_stalls(body):
    def dst_of(ins):
        if ins.startswith(".insn i 0x0b"):
            return ins.split(",")[2].strip()
        if ins.startswith(".insn r 0x0b"):
            return ins.split(",")[3].strip()
        return None
    stalls = 0
    for a, b in zip(body, body[1:]):
        d = dst_of(a)
        if d and d in [x.strip() for x in b.split(",")[3:]]:
            stalls += 1
    return stalls


def main():
    print("/* Generated at build time by basic_kernels/tools/gen_chw2.py; do not edit. */")
    print("#ifndef BK_CONV_CHW2_GAP8_H")
    print("#define BK_CONV_CHW2_GAP8_H")
    print()
    print("/* Constants of a call: channel count, pointer jumps (bytes) after the last input word of")
    print(" * a row (to the next row / to the first row of the next channel), clip bound, p.insertr")
    print(" * control ((N - 1) << 5: N bits at bit 0) and rounding bit of the state update. */")
    print("typedef struct {")
    print("  uint32_t cnt;")
    print("  int32_t rowj, chanj;")
    print("  int32_t bound, ins, rnd;")
    print("} chw2_k_t;")
    print()
    table = []
    for k, s in CONFIGS:
        for P in PIXELS:
            name, nwords, w0, text = gen(k, s, P)
            print(text)
            print()
            table.append((k, s, P, name, nwords, w0))
    print("/* Run kernels: the arguments, read by offset (keep the order). */")
    print("typedef struct {")
    print("  const int16_t *xv, *xh, *w; /* the first run's V and H words, channel 0 weights */")
    print("  int16_t* dst;               /* first output; in: the state (the bias if first) */")
    print("  uint32_t nruns, cnt;        /* runs; input channels */")
    print("  int32_t vj, hj, bound, ins, rnd, n;")
    print("  int32_t dv, dh, dw, ddst; /* bytes from the end of a run to the next one's start */")
    print("} chw2v_run_t;")
    print()
    for s in V_STRIDES:
        for P in RUN_PIXELS[s]:
            print(gen_row(s, P))
            print()
    print("/* Two-channel run kernels (stride 2): the arguments, read by offset (keep the order). */")
    print("typedef struct {")
    print("  const int16_t *xv, *xh; /* the first run's V and H words */")
    print("  const int16_t* w;       /* the pair's weights, interleaved per input channel */")
    print("  int16_t* dst;           /* A's first output; B's is plane bytes after */")
    print("  uint32_t nruns, cnt;")
    print("  int32_t vj, hj, bound, ins, rnd, n;")
    print("  int32_t dv, dh, dw, ddst; /* bytes from the end of a run to the next one's start */")
    print("  int32_t plane;")
    print("} chw2v_run2_t;")
    print(f"#define CHW2V_RUN2_MAX {RUN2_PMAX}")
    print()
    for P in range(1, RUN2_PMAX + 1):
        print(gen_run2(P))
        print()
    print("typedef void (*chw2v_run2_fn_t)(const chw2v_run2_t*);")
    # clang-format puts one name a line, aligned after the brace, when the list does not fit.
    head = "static chw2v_run2_fn_t const chw2v_runs2[CHW2V_RUN2_MAX + 1] = {"
    names = ["NULL"] + [f"bk__chw2v_run2_s2p{P}" for P in range(1, RUN2_PMAX + 1)]
    print(head + (",\n" + " " * len(head)).join(names) + "};")
    print()
    print("typedef void (*chw2v_run_fn_t)(const chw2v_run_t*);")
    print("/* [stride - 1][pixels per run], NULL where there is none */")
    rmax = max(max(r) for r in RUN_PIXELS.values())
    print(f"#define CHW2V_RUN_MAX {rmax}")
    print("static chw2v_run_fn_t const chw2v_runs[2][CHW2V_RUN_MAX + 1] = {")
    for s in V_STRIDES:
        names = [f"bk__chw2v_run_s{s}p{P}" if P in RUN_PIXELS[s] else "NULL"
                 for P in range(1, rmax + 1)]
        print("\n".join(fill(["NULL"] + names, "    {", "     ", "},")))
    print("};")
    print()
    print("typedef void (*chw2_fn_t)(int32_t*, const int16_t*, const int16_t*, const chw2_k_t*);")
    print("typedef struct chw2_kernel {")
    print("  uint8_t k, stride, pixels, words; /* words: input words read per window row */")
    print("  uint8_t wfirst;                   /* first weight word of a row that the kernel reads */")
    print("  chw2_fn_t fn;")
    print("} chw2_kernel_t;")
    print("static const chw2_kernel_t chw2_kernels[] = {")
    rows = [f"{{{k}, {s}, {P}, {nwords}, {w0}, {name}}}" for k, s, P, name, nwords, w0 in table]
    print("\n".join(columns(rows, "    ")))
    print("};")
    print()
    print("#endif /* BK_CONV_CHW2_GAP8_H */")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        raise SystemExit("usage: gen_chw2.py OUT.h")
    text = io.StringIO()
    with contextlib.redirect_stdout(text):
        main()
    with open(sys.argv[1], "w") as f:
        f.write(text.getvalue())
