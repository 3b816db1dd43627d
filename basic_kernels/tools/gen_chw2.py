#!/usr/bin/env python3
"""Generates basic_kernels/src/conv_chw2_gap8.h: the GAP8 inner kernels of the
per_input_channel convolution path (conv_chw2.c), one per (k, stride, pixels).

Each kernel computes P consecutive output pixels of one output row for one output channel
over all input channels of the call (a hardware loop over channels). Per channel and window
row it loads the row's weight words, then the row's input words once (each input word is
shared by the pixels whose windows overlap it), issuing pv.sdotsp.h per (pixel, word) and
placing every load at least one instruction before its first use (RI5CY load-use stall).
After the k rows, the 3-instruction state update (clip to 16+N bits, clear the low N bits,
set the rounding bit) runs on each pixel. Loop bodies use no compressed instructions, so the
hardware-loop end offset is a constant.

Usage: gen_chw2.py > basic_kernels/src/conv_chw2_gap8.h
"""

CONFIGS = [(3, 1), (3, 2), (5, 2)]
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
        body.append(f"and %[v{j}], %[v{j}], %[nmask]")
        body.append(f"or %[v{j}], %[v{j}], %[rnd]")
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
               '[bound] "r"(c->bound), [nmask] "r"(c->nmask), [rnd] "r"(c->rnd)')
    clob = ", ".join(f'"{r}"' for r in TEMPS)
    out.append(f'      : {clob}, "memory");')
    out.append("  " + " ".join(f"t[{j}] = v{j};" for j in range(P)))
    out.append("}")
    return name, nwords, wneeded[0], "\n".join(out)


def main():
    print("/* Generated by basic_kernels/tools/gen_chw2.py; do not edit. */")
    print("#ifndef BK_CONV_CHW2_GAP8_H")
    print("#define BK_CONV_CHW2_GAP8_H")
    print()
    print("/* Constants of a call: channel count, pointer jumps (bytes) after the last input word of")
    print(" * a row (to the next row / to the first row of the next channel), clip bound, ~mask and")
    print(" * rounding bit of the state update. */")
    print("typedef struct {")
    print("  uint32_t cnt;")
    print("  int32_t rowj, chanj;")
    print("  int32_t bound, nmask, rnd;")
    print("} chw2_k_t;")
    print()
    table = []
    for k, s in CONFIGS:
        for P in PIXELS:
            name, nwords, w0, text = gen(k, s, P)
            print(text)
            print()
            table.append((k, s, P, name, nwords, w0))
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
