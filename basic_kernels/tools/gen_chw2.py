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

Usage: gen_chw2.py | clang-format > basic_kernels/src/conv_chw2_gap8.h
"""

CONFIGS = [(5, 2)]  # k=3 uses the V+H kernels below
V_STRIDES = [1, 2]
PIXELS = range(1, 9)
TEMPS = ["t0", "t1", "t2", "t3", "t4", "t5", "t6"]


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
    last_use = {}
    order = [(j, m, t) for j in range(P) for (m, t) in uses[j]]
    for idx, (j, m, t) in enumerate(order):
        last_use[m] = idx

    body = []  # one instruction per entry, as asm text

    def lw4(rd, ptr, inc="4"):
        body.append(f".insn i 0x0b, 2, {rd}, {ptr}, {inc}")  # p.lw rd, inc(ptr!)

    def lwr(rd, ptr, reg):
        body.append(f".insn r 0x0b, 7, 0x10, {rd}, {ptr}, {reg}")  # p.lw rd, reg(ptr!)

    for r in range(k):
        # Weight words of this row (skipping those no pixel uses).
        for t in wneeded:
            nxt = [u for u in wneeded if u > t]
            inc = 4 * ((nxt[0] if nxt else nr + wneeded[0]) - t)
            lw4(wreg[t], "%[w]", str(inc))
        jump = "%[rowj]" if r < k - 1 else "%[chanj]"
        reg_of = {}
        pool = list(free_in)
        loaded = 0

        def load_next():
            nonlocal loaded
            m = loaded
            rd = pool.pop(0)
            reg_of[m] = rd
            if m == nwords - 1:
                lwr(rd, "%[x]", jump)
            else:
                lw4(rd, "%[x]")
            loaded += 1

        while loaded < min(len(free_in), nwords):
            load_next()
        for idx, (j, m, t) in enumerate(order):
            body.append(f".insn r 0x57, 0, 0x5C, %[v{j}], {reg_of[m]}, {wreg[t]}")
            if last_use[m] == idx:
                pool.append(reg_of[m])
                if loaded < nwords:
                    load_next()
    for j in range(P):
        body.append(f".insn r 0x33, 5, 0x0A, %[v{j}], %[v{j}], %[bound]")  # p.clipr
        body.append(f".insn r 0x33, 2, 0x40, %[v{j}], %[rnd], %[ins]")  # p.insertr
    # Load-use check: a load's destination must not be read by the next instruction.
    def dst_of(ins):
        if ins.startswith(".insn i 0x0b") or ins.startswith(".insn r 0x0b"):
            return ins.split(",")[2].strip() if ins.startswith(".insn i") else ins.split(",")[3].strip()
        return None
    stalls = 0
    for a, b in zip(body, body[1:]):
        d = dst_of(a)
        if d and d in [x.strip() for x in b.split(",")[3:]]:
            stalls += 1
    name = f"chw2_k{k}s{s}p{P}"
    out = []
    out.append(f"/* k={k} stride={s}, {P} pixel(s): {len(body)} instructions per input channel, "
               f"{stalls} load-use stall(s), {P * k * k} MAC. */")
    out.append(f"static void {name}(int32_t* t, const int16_t* x, const int16_t* w, const chw2_k_t* c) {{")
    out.append("  " + " ".join(f"int32_t v{j} = t[{j}];" for j in range(P)))
    out.append("  __asm__ volatile(")
    out.append('      ".balign 4\\n.option push\\n.option norvc\\n"')
    out.append(f'      ".insn i 0x7b, 4, x0, %[cnt], {2 * len(body)}\\n" /* lp.setup L0, cnt */')
    for ins in body:
        out.append(f'      "{ins}\\n"')
    out.append('      ".option pop\\n"')
    outs = ", ".join(f'[v{j}] "+r"(v{j})' for j in range(P))
    out.append(f'      : {outs}, [x] "+r"(x), [w] "+r"(w)')
    out.append('      : [cnt] "r"(c->cnt), [rowj] "r"(c->rowj), [chanj] "r"(c->chanj), '
               '[bound] "r"(c->bound), [ins] "r"(c->ins), [rnd] "r"(c->rnd)')
    clob = ", ".join(f'"{r}"' for r in TEMPS)
    out.append(f'      : {clob}, "memory");')
    out.append("  " + " ".join(f"t[{j}] = v{j};" for j in range(P)))
    out.append("}")
    return name, nwords, wneeded[0], "\n".join(out)


def schedule(body, weights, words, uses, jump, wreg_names, temps):
    """Loads the weights, then streams the input words through the free temporaries, one
    pv.sdotsp.h per (pixel, word) use, loading each word as soon as a register is free."""
    for i, _ in enumerate(weights):
        body.append(f".insn i 0x0b, 2, {wreg_names[i]}, %[w], 4")
    order = [(j, m, t) for j in range(len(uses)) for (m, t) in uses[j]]
    last_use = {}
    for idx, (j, m, t) in enumerate(order):
        last_use[m] = idx
    pool = list(temps[len(weights):])
    reg_of = {}
    loaded = 0

    def load_next():
        nonlocal loaded
        m = loaded
        rd = pool.pop(0)
        reg_of[m] = rd
        if m == words - 1:
            body.append(f".insn r 0x0b, 7, 0x10, {rd}, {jump[0]}, {jump[1]}")
        else:
            body.append(f".insn i 0x0b, 2, {rd}, {jump[0]}, 4")
        loaded += 1

    while pool and loaded < words:
        load_next()
    for idx, (j, m, t) in enumerate(order):
        body.append(f".insn r 0x57, 0, 0x5C, %[v{j}], {reg_of[m]}, {wreg_names[t]}")
        if last_use[m] == idx:
            pool.append(reg_of[m])
            if loaded < words:
                load_next()


def v_body(s, P):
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
    schedule(body, range(3), v_words, v_uses, ("%[xv]", "%[vj]"), TEMPS[:3], TEMPS)
    schedule(body, range(nh), h_words, h_uses, ("%[xh]", "%[hj]"), TEMPS[:nh], TEMPS)
    for j in range(P):
        body.append(f".insn r 0x33, 5, 0x0A, %[v{j}], %[v{j}], %[bound]")  # p.clipr
        body.append(f".insn r 0x33, 2, 0x40, %[v{j}], %[rnd], %[ins]")  # p.insertr
    return body, v_words, h_words


# Registers of the run kernels (a whole-function asm, so all 28 free registers are ours):
# up to 11 states, the 7 temporaries of v_body, 3 pointers, the output, 5 constants, a0.
ROW_REGS = {"xv": "a1", "xh": "a2", "w": "a3", "vj": "s8", "hj": "s9", "bound": "s10",
            "ins": "s11", "rnd": "ra"}
ROW_ACC = [f"s{i}" for i in range(8)] + ["a4", "a5", "a6"]
ROW_DST = "a7"
RUN_PIXELS = {1: range(1, 12), 2: range(1, 9)}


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

    A run is P consecutive pixels of a row; after the channel loop the V, H and weight
    pointers move on by dv / dh / dw bytes and the output by ddst (past its own 2P): to the
    next run along a row or down the rows of a narrow map (a column block per call). Per
    run: load the P states from the output (int16) as T = (state << N) | 2^(N-1), the
    channel loop (hardware loop 0), then T >> N (a ReLU on the last call is the caller's) and the
    stores; the runs are hardware loop 1. About 30 + 4P instructions per run, where the C
    code around one kernel call cost about 170."""
    body, _, _ = v_body(s, P)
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
    dst = ROW_DST
    tmp = ["t2", "t3", "t4", "t5"]
    run = [f"lw t1, {off1('n')}(a0)", f"lw t0, {off1('cnt')}(a0)"]
    for j in range(min(P, 4)):
        run.append(f"lh {tmp[j]}, {2 * j}({dst})")
    for j in range(P):
        run.append(f"sll {acc[j]}, {tmp[j % 4]}, t1")
        if j + 4 < P:
            run.append(f"lh {tmp[j % 4]}, {2 * (j + 4)}({dst})")
    for j in range(P):
        run.append(f"or {acc[j]}, {acc[j]}, ra")
    run.append(f".insn i 0x7b, 4, x0, t0, {2 * len(body)}")  # lp.setup L0, cnt
    run += body
    run += [f"lw t1, {off1('n')}(a0)", f"lw t3, {off1('dv')}(a0)", f"lw t4, {off1('dh')}(a0)",
            f"lw t5, {off1('dw')}(a0)", f"lw t6, {off1('ddst')}(a0)"]
    for j in range(P):
        run.append(f"sra {acc[j]}, {acc[j]}, t1")
    for j in range(P):
        run.append(f".insn s 0x2b, 1, {acc[j]}, 2({dst})")  # p.sh, 2(dst!)
    run += ["add a1, a1, t3", "add a2, a2, t4", "add a3, a3, t5", f"add {dst}, {dst}, t6"]
    name = f"bk__chw2v_run_s{s}p{P}"
    saves = ["ra"] + [f"s{i}" for i in range(12)]
    pro = [f"addi sp, sp, -{4 * 14}"] + [f"sw {r}, {4 * i}(sp)" for i, r in enumerate(saves)]
    pro += [f"lw a1, {off1('xv')}(a0)", f"lw a2, {off1('xh')}(a0)", f"lw a3, {off1('w')}(a0)",
            f"lw {dst}, {off1('dst')}(a0)", f"lw s8, {off1('vj')}(a0)", f"lw s9, {off1('hj')}(a0)",
            f"lw s10, {off1('bound')}(a0)", f"lw s11, {off1('ins')}(a0)",
            f"lw ra, {off1('rnd')}(a0)", f"lw t0, {off1('nruns')}(a0)", "nop"]
    # lp.setup L1, nruns: the end is the last instruction of the run body.
    pro.append(f".insn i 0x7b, 4, x1, t0, {2 * len(run)}")
    epi = [f"lw {r}, {4 * i}(sp)" for i, r in enumerate(saves)] + [f"addi sp, sp, {4 * 14}", "ret"]
    out = [f"/* k=3 stride={s}, runs of {P} pixel(s): {len(body)} instructions per input channel, "
           f"{len(run) - len(body)} per run. */"]
    out.append(f"void {name}(const chw2v_run_t* r);")
    return "\n".join(out + asm_function(name, pro + run + epi))


def stream(body, words, uses, ptr, jump, temps):
    """Streams `words` input words from ptr (the last one with the register jump) through
    `temps`, in word order: every (accumulator, weight register) use of a word right after
    its load, the next word loading while the current one is in use."""
    pool = list(temps)
    reg_of, loaded = {}, 0

    def load_next():
        nonlocal loaded
        rd = pool.pop(0)
        reg_of[loaded] = rd
        if loaded == words - 1:
            body.append(f".insn r 0x0b, 7, 0x10, {rd}, {ptr}, {jump}")  # p.lw rd, jump(ptr!)
        else:
            body.append(f".insn i 0x0b, 2, {rd}, {ptr}, 4")  # p.lw rd, 4(ptr!)
        loaded += 1

    while pool and loaded < words:
        load_next()
    for m in range(words):
        for acc, wreg in uses.get(m, []):
            body.append(f".insn r 0x57, 0, 0x5C, {acc}, {reg_of[m]}, {wreg}")
        pool.append(reg_of[m])
        if loaded < words:
            load_next()


def load_weights(body, regs):
    """The next weight words of the pair (pointer a3, post-increment)."""
    for r in regs:
        body.append(f".insn i 0x0b, 2, {r}, a3, 4")


# The two-channel kernels' arguments (struct chw2v_run2_t), by byte offset.
RUN2_FIELDS = ["xv", "xh", "w", "dst", "nruns", "cnt", "vj", "hj", "bound", "ins", "rnd", "n",
               "dv", "dh", "dw", "ddst", "plane"]
RUN2_PMAX = 5


def off2(field):
    return 4 * RUN2_FIELDS.index(field)


def gen_run2(P):
    """bk__chw2v_run2_s2p<P>: as the run kernels, for two output channels (A, B) at once,
    stride 2: every input word loaded once serves both channels (97 instructions per 90 MAC
    at P = 5, where one channel takes 87 per 72). The pair's weights are interleaved per
    input channel (A's V words, B's, A's H words, B's) behind one pointer. The registers are
    all used: 2P states, 6 weights + 2 streamed words, 3 pointers, the output, 2 jumps, 3
    constants, a0."""
    accA = [f"s{j}" for j in range(P)]
    accB = (["s5", "s6", "s7", "a4", "a6"] if P == 5 else [f"s{4 + j}" for j in range(4)])[:P]
    wA, wB = ["t0", "t1", "t2"], ["t3", "t4", "t5"]
    st = ["t6", "s8"]
    body = []
    # V phase: weights (w[a][kx], w[a+1][kx]) kx = 0..2 of A and B; pixel j reads V words
    # 2j + kx.
    load_weights(body, wA + wB)
    uses = {}
    for j in range(P):
        for kx in range(3):
            uses.setdefault(2 * j + kx, []).extend([(accA[j], wA[kx]), (accB[j], wB[kx])])
    stream(body, 2 * (P - 1) + 3, uses, "a1", "a7", st)
    # H phase: even form (w0, w1), (w2, 0); pixel j reads H words j and j + 1.
    hA, hB = ["t0", "t1"], ["t3", "t4"]
    load_weights(body, hA + hB)
    uses = {}
    for j in range(P):
        for i in range(2):
            uses.setdefault(j + i, []).extend([(accA[j], hA[i]), (accB[j], hB[i])])
    stream(body, P + 1, uses, "a2", "s9", ["t2", "t5", "t6", "s8"])
    for acc in accA + accB:
        body.append(f".insn r 0x33, 5, 0x0A, {acc}, {acc}, s10")  # p.clipr
        body.append(f".insn r 0x33, 2, 0x40, {acc}, ra, s11")  # p.insertr
    # B's outputs are `plane` bytes after A's (t6 while the states move).
    run = [f"lw t6, {off2('plane')}(a0)", f"lw t1, {off2('n')}(a0)", "add t6, a5, t6"]
    for j in range(P):
        run.append(f"lh t2, {2 * j}(a5)")
        run.append(f"lh t3, {2 * j}(t6)")
        run.append(f"sll {accA[j]}, t2, t1")
        run.append(f"sll {accB[j]}, t3, t1")
    for acc in accA + accB:
        run.append(f"or {acc}, {acc}, ra")
    run.append(f"lw t0, {off2('cnt')}(a0)")
    run.append("nop")
    run.append(f".insn i 0x7b, 4, x0, t0, {2 * len(body)}")  # lp.setup L0, cnt
    run += body
    run += [f"lw t6, {off2('plane')}(a0)", f"lw t1, {off2('n')}(a0)", "add t6, a5, t6"]
    for acc in accA + accB:
        run.append(f"sra {acc}, {acc}, t1")
    for j in range(P):
        run.append(f"sh {accB[j]}, {2 * j}(t6)")
    for j in range(P):
        run.append(f".insn s 0x2b, 1, {accA[j]}, 2(a5)")  # p.sh, 2(dst!)
    run += [f"lw t3, {off2('dv')}(a0)", f"lw t4, {off2('dh')}(a0)", f"lw t5, {off2('dw')}(a0)",
            f"lw t6, {off2('ddst')}(a0)", "add a1, a1, t3", "add a2, a2, t4", "add a3, a3, t5",
            "add a5, a5, t6"]
    name = f"bk__chw2v_run2_s2p{P}"
    saves = ["ra"] + [f"s{i}" for i in range(12)]
    pro = [f"addi sp, sp, -{4 * 14}"] + [f"sw {r}, {4 * i}(sp)" for i, r in enumerate(saves)]
    pro += [f"lw a1, {off2('xv')}(a0)", f"lw a2, {off2('xh')}(a0)", f"lw a3, {off2('w')}(a0)",
            f"lw a5, {off2('dst')}(a0)", f"lw a7, {off2('vj')}(a0)", f"lw s9, {off2('hj')}(a0)",
            f"lw s10, {off2('bound')}(a0)", f"lw s11, {off2('ins')}(a0)",
            f"lw ra, {off2('rnd')}(a0)", f"lw t0, {off2('nruns')}(a0)", "nop"]
    pro.append(f".insn i 0x7b, 4, x1, t0, {2 * len(run)}")  # lp.setup L1, nruns
    epi = [f"lw {r}, {4 * i}(sp)" for i, r in enumerate(saves)] + [f"addi sp, sp, {4 * 14}", "ret"]
    stalls = count_stalls(body)
    out = [f"/* k=3 stride=2, two output channels, runs of {P} pixel(s): {len(body)} instructions "
           f"per input channel ({stalls} load-use stall(s), {2 * P * 9} MAC), "
           f"{len(run) - len(body)} per run. */"]
    out.append(f"void {name}(const chw2v_run2_t* r);")
    return "\n".join(out + asm_function(name, pro + run + epi))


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
    print("/* Generated by basic_kernels/tools/gen_chw2.py; do not edit. */")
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
    print("static chw2v_run2_fn_t const chw2v_runs2[CHW2V_RUN2_MAX + 1] = {NULL, " +
          ", ".join(f"bk__chw2v_run2_s2p{P}" for P in range(1, RUN2_PMAX + 1)) + "};")
    print()
    print("typedef void (*chw2v_run_fn_t)(const chw2v_run_t*);")
    print("/* [stride - 1][pixels per run], NULL where there is none */")
    print("#define CHW2V_RUN_MAX 11")
    print("static chw2v_run_fn_t const chw2v_runs[2][CHW2V_RUN_MAX + 1] = {")
    for s in V_STRIDES:
        names = [f"bk__chw2v_run_s{s}p{P}" if P in RUN_PIXELS[s] else "NULL" for P in range(1, 12)]
        print("    {NULL, " + ", ".join(names) + "},")
    print("};")
    print()
    print("typedef void (*chw2_fn_t)(int32_t*, const int16_t*, const int16_t*, const chw2_k_t*);")
    print("typedef struct chw2_kernel {")
    print("  uint8_t k, stride, pixels, words; /* words: input words read per window row */")
    print("  uint8_t wfirst; /* first weight word of a row that the kernel reads */")
    print("  chw2_fn_t fn;")
    print("} chw2_kernel_t;")
    print("static const chw2_kernel_t chw2_kernels[] = {")
    for k, s, P, name, nwords, w0 in table:
        print(f"    {{{k}, {s}, {P}, {nwords}, {w0}, {name}}},")
    print("};")
    print()
    print("#endif /* BK_CONV_CHW2_GAP8_H */")


if __name__ == "__main__":
    main()
