/* Xpulp v2 (GAP8) instructions, emitted with .insn (GAP8.md encodings), against
 * hand-computed results. Exit status = number of failures. */
#include "tst.h"

#define STR_(x) #x
#define STR(x) STR_(x)
/* SIMD funct7 = funct5 << 2 | bit26 << 1. */
#define PV(f3, f7, a, b)                                                  \
  ({                                                                      \
    uint32_t r_;                                                          \
    __asm__ volatile(".insn r 0x57, " STR(f3) ", " STR(f7) ", %0, %1, %2" \
                     : "=r"(r_)                                           \
                     : "r"(a), "r"(b));                                   \
    r_;                                                                   \
  })
#define PV1(f3, f7, a)                                                                          \
  ({                                                                                            \
    uint32_t r_;                                                                                \
    __asm__ volatile(".insn r 0x57, " STR(f3) ", " STR(f7) ", %0, %1, x0" : "=r"(r_) : "r"(a)); \
    r_;                                                                                         \
  })
#define PVACC(f3, f7, acc, a, b)                                          \
  ({                                                                      \
    uint32_t r_ = (acc);                                                  \
    __asm__ volatile(".insn r 0x57, " STR(f3) ", " STR(f7) ", %0, %1, %2" \
                     : "+r"(r_)                                           \
                     : "r"(a), "r"(b));                                   \
    r_;                                                                   \
  })
/* .sci: imm12 = funct6 << 6 | imm[0] << 5 | imm[5:1], as a signed 12-bit value. */
#define SCI12(f6, imm) \
  ((((f6) << 6) | (((imm)&1) << 5) | (((imm) >> 1) & 31)) - (((f6) >= 32) ? 4096 : 0))
#define PVSCI(f3, f6, imm, a)                                \
  ({                                                         \
    uint32_t r_;                                             \
    __asm__ volatile(".insn i 0x57, " STR(f3) ", %0, %1, %2" \
                     : "=r"(r_)                              \
                     : "r"(a), "i"(SCI12(f6, imm)));         \
    r_;                                                      \
  })
#define PVSCIACC(f3, f6, imm, acc, a)                        \
  ({                                                         \
    uint32_t r_ = (acc);                                     \
    __asm__ volatile(".insn i 0x57, " STR(f3) ", %0, %1, %2" \
                     : "+r"(r_)                              \
                     : "r"(a), "i"(SCI12(f6, imm)));         \
    r_;                                                      \
  })
#define XR(f3, f7, a, b)                                                  \
  ({                                                                      \
    uint32_t r_;                                                          \
    __asm__ volatile(".insn r 0x33, " STR(f3) ", " STR(f7) ", %0, %1, %2" \
                     : "=r"(r_)                                           \
                     : "r"(a), "r"(b));                                   \
    r_;                                                                   \
  })
#define XR1(f3, f7, a)                                                                          \
  ({                                                                                            \
    uint32_t r_;                                                                                \
    __asm__ volatile(".insn r 0x33, " STR(f3) ", " STR(f7) ", %0, %1, x0" : "=r"(r_) : "r"(a)); \
    r_;                                                                                         \
  })
#define XACC(f3, f7, acc, a, b)                                           \
  ({                                                                      \
    uint32_t r_ = (acc);                                                  \
    __asm__ volatile(".insn r 0x33, " STR(f3) ", " STR(f7) ", %0, %1, %2" \
                     : "+r"(r_)                                           \
                     : "r"(a), "r"(b));                                   \
    r_;                                                                   \
  })
#define CLIPI(f3, a, n)                                      \
  ({                                                         \
    uint32_t r_;                                             \
    __asm__ volatile(".insn i 0x33, " STR(f3) ", %0, %1, %2" \
                     : "=r"(r_)                              \
                     : "r"(a), "i"(0x140 | (n)));            \
    r_;                                                      \
  })
/* Bit manipulation, immediate form: imm12 = 0b11 << 10 | Is3 << 5 | Is2 (width - 1, position),
 * as a signed 12-bit value. acc is the old rd (read by p.insert). */
#define BITI(f3, acc, a, is3, is2)                                          \
  ({                                                                        \
    uint32_t r_ = (acc);                                                    \
    __asm__ volatile(".insn i 0x33, " STR(f3) ", %0, %1, %2"                \
                     : "+r"(r_)                                             \
                     : "r"(a), "i"((0xc00 | ((is3) << 5) | (is2)) - 4096)); \
    r_;                                                                     \
  })
/* Register form (funct7 0x40): rs2 = Is3 << 5 | Is2. */
#define BITR(f3, acc, a, is3, is2) XACC(f3, 0x40, acc, a, ((is3) << 5) | (is2))

static volatile uint32_t mem[8] = {0x11111111, 0x22222222, 0x83338333, 0x44444444, 0, 0, 0, 0};

int main(void) {
  /* SIMD arithmetic, .h (funct3 0), .b (1), .sc (4/5), .sci (6/7) */
  tst_check("pv.add.h", PV(0, 0x00, 0x00010002, 0x00030004), 0x00040006);
  tst_check("pv.add.h.wrap", PV(0, 0x00, 0x7fff0001, 0x00010001), 0x80000002);
  tst_check("pv.add.b", PV(1, 0x00, 0x01020304, 0x10203040), 0x11223344);
  tst_check("pv.add.b.wrap", PV(1, 0x00, 0x000000ff, 0x00000001), 0);
  tst_check("pv.add.sc.h", PV(4, 0x00, 0x00010002, 0x00000003), 0x00040005);
  tst_check("pv.add.sc.b", PV(5, 0x00, 0x01020304, 0x00000101), 0x02030405);
  tst_check("pv.add.sci.h", PVSCI(6, 0x00, -1, 0x00010002), 0x00000001);
  tst_check("pv.add.sci.b", PVSCI(7, 0x00, 3, 0x01020304), 0x04050607);
  tst_check("pv.sub.h", PV(0, 0x04, 0x00050001, 0x00010002), 0x0004ffff);
  tst_check("pv.sub.b", PV(1, 0x04, 0x05050505, 0x01020304), 0x04030201);
  tst_check("pv.avg.h", PV(0, 0x08, 0xfffe0004, 0x00020002), 0x00000003);
  tst_check("pv.avgu.h", PV(0, 0x0c, 0xfffe0004, 0x00020002), 0x80000003);
  tst_check("pv.min.h", PV(0, 0x10, 0xffff0005, 0x00010003), 0xffff0003);
  tst_check("pv.minu.h", PV(0, 0x14, 0xffff0005, 0x00010003), 0x00010003);
  tst_check("pv.max.h", PV(0, 0x18, 0xffff0005, 0x00010003), 0x00010005);
  tst_check("pv.maxu.h", PV(0, 0x1c, 0xffff0005, 0x00010003), 0xffff0005);
  tst_check("pv.max.b", PV(1, 0x18, 0x80ff017f, 0x01010101), 0x0101017f);
  tst_check("pv.maxu.b", PV(1, 0x1c, 0x80ff017f, 0x01010101), 0x80ff017f);
  tst_check("pv.min.b", PV(1, 0x10, 0x80ff017f, 0x01010101), 0x80ff0101);
  tst_check("pv.minu.b", PV(1, 0x14, 0x80ff017f, 0x01010101), 0x01010101);
  tst_check("pv.max.sc.h", PV(4, 0x18, 0xffff0005, 0x00000000), 0x00000005);
  tst_check("pv.srl.h", PV(0, 0x20, 0x80008000, 0x00010004), 0x40000800);
  tst_check("pv.sra.h", PV(0, 0x24, 0x80008000, 0x00010004), 0xc000f800);
  tst_check("pv.sll.h", PV(0, 0x28, 0x00010001, 0x00040001), 0x00100002);
  tst_check("pv.sra.sci.b", PVSCI(7, 0x12, 1, 0x80402010), 0xc0201008);
  tst_check("pv.or.h", PV(0, 0x2c, 0xf000000f, 0x0f0000f0), 0xff0000ff);
  tst_check("pv.xor.b", PV(1, 0x30, 0xff00ff00, 0x0f0f0f0f), 0xf00ff00f);
  tst_check("pv.and.h", PV(0, 0x34, 0xff00ff00, 0x0ff00ff0), 0x0f000f00);
  tst_check("pv.abs.h", PV1(0, 0x38, 0xfffe0005), 0x00020005);
  tst_check("pv.abs.b", PV1(1, 0x38, 0xff80017f), 0x0180017f);
  tst_check("pv.extract.h", PVSCI(6, 0x1e, 1, 0x80010002), 0xffff8001);
  tst_check("pv.extractu.h", PVSCI(6, 0x24, 1, 0x80010002), 0x8001);
  tst_check("pv.extract.b", PVSCI(7, 0x1e, 3, 0x80112233), 0xffffff80);
  tst_check("pv.extractu.b", PVSCI(7, 0x24, 2, 0x80112233), 0x11);
  tst_check("pv.insert.h", PVSCIACC(6, 0x2c, 0, 0x11112222, 0x3333), 0x11113333);
  tst_check("pv.insert.b", PVSCIACC(7, 0x2c, 1, 0x11223344, 0xab), 0x1122ab44);
  /* dot products */
  tst_check("pv.dotsp.h", PV(0, 0x4c, 0x0002fffd, 0x00040005), 0xfffffff9);
  tst_check("pv.dotup.h", PV(0, 0x40, 0xffff0001, 0x00020003), 0x00020001);
  tst_check("pv.dotusp.h", PV(0, 0x44, 0xffff0001, 0xffff0003), 0xffff0004);
  tst_check("pv.sdotsp.h", PVACC(0, 0x5c, 100, 0x0002fffd, 0x00040005), 93);
  tst_check("pv.sdotup.h", PVACC(0, 0x50, 1, 0xffff0001, 0x00020003), 0x00020002);
  tst_check("pv.sdotusp.h", PVACC(0, 0x54, 4, 0xffff0001, 0xffff0003), 0xffff0008);
  tst_check("pv.dotup.b", PV(1, 0x40, 0xff020304, 0x02010101), 519);
  tst_check("pv.dotsp.b", PV(1, 0x4c, 0xff020304, 0x02010101), 7);
  tst_check("pv.dotusp.b", PV(1, 0x44, 0xff020304, 0xff010101), 0xffffff0a);
  tst_check("pv.sdotsp.b", PVACC(1, 0x5c, 1000, 0xff020304, 0x02010101), 1007);
  tst_check("pv.sdotup.b", PVACC(1, 0x50, 1, 0xff020304, 0x02010101), 520);
  tst_check("pv.sdotusp.b", PVACC(1, 0x54, 6, 0xff020304, 0xff010101), 0xffffff10);
  tst_check("pv.dotsp.sc.h", PV(4, 0x4c, 0x0002fffd, 3), 0xfffffffd);
  tst_check("pv.dotsp.sci.h", PVSCI(6, 0x26, -2, 0x0002fffd), 2);
  tst_check("pv.sdotsp.sc.b", PVACC(5, 0x5c, 0, 0x01020304, 2), 20);
  tst_check("pv.sdotsp.sci.b", PVSCIACC(7, 0x2e, -1, 5, 0x01020304), 0xfffffffb);
  /* shuffles, pack, compares */
  tst_check("pv.shuffle.h", PV(0, 0x60, 0x11112222, 0x00000001), 0x22221111);
  tst_check("pv.shuffle.b", PV(1, 0x60, 0x44332211, 0x00010203), 0x11223344);
  tst_check("pv.shuffle2.h", PVACC(0, 0x64, 0xaaaabbbb, 0xccccdddd, 0x00000001), 0xbbbbaaaa);
  tst_check("pv.shuffle2.h.rs1", PVACC(0, 0x64, 0xaaaabbbb, 0xccccdddd, 0x00030002), 0xccccdddd);
  tst_check("pv.shuffle2.b", PVACC(1, 0x64, 0x44332211, 0x88776655, 0x04050607), 0x55667788);
  tst_check("pv.pack.h", PV(0, 0x68, 0x1234abcd, 0x5678ef01), 0xabcdef01);
  tst_check("pv.cmpeq.h", PV(0, 0x02, 0x00010002, 0x00010003), 0xffff0000);
  tst_check("pv.cmpne.h", PV(0, 0x06, 0xffff0001, 0x00010001), 0xffff0000);
  tst_check("pv.cmpgt.b", PV(1, 0x0a, 0x80010203, 0x00010100), 0x0000ffff);
  tst_check("pv.cmpge.h", PV(0, 0x0e, 0xffff0001, 0x00010001), 0x0000ffff);
  tst_check("pv.cmplt.h", PV(0, 0x12, 0xffff0001, 0x00010001), 0xffff0000);
  tst_check("pv.cmple.h", PV(0, 0x16, 0xffff0001, 0x00010001), 0xffffffff);
  tst_check("pv.cmpgtu.b", PV(1, 0x1a, 0x80010203, 0x00010100), 0xff00ffff);
  tst_check("pv.cmpgeu.h", PV(0, 0x1e, 0xffff0001, 0x00010001), 0xffffffff);
  tst_check("pv.cmpltu.h", PV(0, 0x22, 0xffff0001, 0x00010001), 0);
  tst_check("pv.cmpleu.h", PV(0, 0x26, 0xffff0001, 0x00010001), 0x0000ffff);
  tst_check("pv.cmpeq.sci.b", PVSCI(7, 0x01, 2, 0x02010203), 0xff00ff00);
  /* scalar Xpulp */
  tst_check("p.mac", XACC(0, 0x21, 10, 3, 4), 22);
  tst_check("p.msu", XACC(1, 0x21, 10, 3, 4), (uint32_t)-2);
  tst_check("p.max", XR(6, 0x02, (uint32_t)-1, 1), 1);
  tst_check("p.min", XR(4, 0x02, (uint32_t)-1, 1), (uint32_t)-1);
  tst_check("p.maxu", XR(7, 0x02, (uint32_t)-1, 1), (uint32_t)-1);
  tst_check("p.minu", XR(5, 0x02, (uint32_t)-1, 1), 1);
  tst_check("p.abs", XR1(0, 0x02, (uint32_t)-5), 5);
  tst_check("p.slet", XR(2, 0x02, (uint32_t)-1, 1), 1);
  tst_check("p.sletu", XR(3, 0x02, (uint32_t)-1, 1), 0);
  tst_check("p.clip", CLIPI(1, 300, 8), 127);
  tst_check("p.clip.neg", CLIPI(1, (uint32_t)-300, 8), (uint32_t)-128);
  tst_check("p.clipu", CLIPI(2, 300, 8), 127);
  tst_check("p.clipu.neg", CLIPI(2, (uint32_t)-5, 8), 0);
  tst_check("p.clipr", XR(5, 0x0a, 300, 100), 100);
  tst_check("p.clipr.neg", XR(5, 0x0a, (uint32_t)-300, 100), (uint32_t)-101);
  tst_check("p.clipur", XR(6, 0x0a, 300, 100), 100);
  tst_check("p.clipur.neg", XR(6, 0x0a, (uint32_t)-3, 100), 0);
  /* bit fields: width Is3 + 1 at bit Is2; a field passing bit 31 ends there */
  tst_check("p.extract", BITI(0, 0, 0x00000f70, 7, 4), 0xfffffff7);
  tst_check("p.extract.pos", BITI(0, 0, 0x00000370, 3, 4), 7);
  tst_check("p.extract.top", BITI(0, 0, 0x80000000, 7, 28), 0xfffffff8);
  tst_check("p.extractu", BITI(1, 0, 0x00000f70, 7, 4), 0xf7);
  tst_check("p.extractu.top", BITI(1, 0, 0xf0000000, 7, 28), 0xf);
  tst_check("p.insert", BITI(2, 0xffffffff, 0x5, 3, 8), 0xfffff5ff);
  tst_check("p.insert.low", BITI(2, 0x12345678, 0x40, 6, 0), 0x12345640);
  tst_check("p.insert.top", BITI(2, 0x0, 0xff, 7, 28), 0xf0000000);
  tst_check("p.bclr", BITI(3, 0, 0xffffffff, 7, 4), 0xfffff00f);
  tst_check("p.bset", BITI(4, 0, 0x0, 0, 31), 0x80000000);
  tst_check("p.bset.wide", BITI(4, 0, 0x1, 31, 0), 0xffffffff);
  tst_check("p.extractr", BITR(0, 0, 0x00000f70, 7, 4), 0xfffffff7);
  tst_check("p.extractur", BITR(1, 0, 0x00000f70, 7, 4), 0xf7);
  tst_check("p.insertr", BITR(2, 0x7fffe3ff, 0x100, 8, 0), 0x7fffe300);
  tst_check("p.insertr.mid", BITR(2, 0xffffffff, 0x0, 3, 8), 0xfffff0ff);
  tst_check("p.bclrr", BITR(3, 0, 0xffffffff, 7, 4), 0xfffff00f);
  tst_check("p.bsetr", BITR(4, 0, 0x0, 3, 8), 0x00000f00);
  tst_check("p.exths", XR1(4, 0x08, 0x18000), 0xffff8000);
  tst_check("p.exthz", XR1(5, 0x08, 0x18000), 0x8000);
  tst_check("p.extbs", XR1(6, 0x08, 0x180), 0xffffff80);
  tst_check("p.extbz", XR1(7, 0x08, 0x180), 0x80);
  tst_check("p.ff1", XR1(0, 0x08, 0x50), 4);
  tst_check("p.fl1", XR1(1, 0x08, 0x50), 6);
  tst_check("p.clb", XR1(2, 0x08, 0x0000ffff), 15);
  tst_check("p.cnt", XR1(3, 0x08, 0xff01), 9);
  /* post-increment and register-register loads and stores */
  {
    uint32_t p = (uint32_t)(uintptr_t)mem, v;
    __asm__ volatile(".insn i 0x0b, 2, %0, %1, 4" : "=r"(v), "+r"(p));
    tst_check("p.lw.pi", v, 0x11111111);
    tst_check("p.lw.pi.base", p, (uint32_t)(uintptr_t)mem + 4);
    __asm__ volatile(".insn i 0x0b, 1, %0, %1, 2" : "=r"(v), "+r"(p));
    tst_check("p.lh.pi", v, 0x2222);
    __asm__ volatile(".insn i 0x0b, 0, %0, %1, 6" : "=r"(v), "+r"(p));
    tst_check("p.lb.pi", v, 0x22);
    tst_check("p.lb.pi.base", p, (uint32_t)(uintptr_t)mem + 12);
    p = (uint32_t)(uintptr_t)mem + 8;
    __asm__ volatile(".insn i 0x0b, 5, %0, %1, 2" : "=r"(v), "+r"(p));
    tst_check("p.lhu.pi", v, 0x8333);
    __asm__ volatile(".insn i 0x0b, 4, %0, %1, 1" : "=r"(v), "+r"(p));
    tst_check("p.lbu.pi", v, 0x33);
    p = (uint32_t)(uintptr_t)mem;
    __asm__ volatile(".insn r 0x0b, 7, 0x10, %0, %1, %2" : "=r"(v), "+r"(p) : "r"(8));
    tst_check("p.lw.rpi", v, 0x11111111);
    tst_check("p.lw.rpi.base", p, (uint32_t)(uintptr_t)mem + 8);
    __asm__ volatile(".insn r 0x0b, 7, 0x08, %0, %1, %2" : "=r"(v), "+r"(p) : "r"(2));
    tst_check("p.lh.rpi", v, 0xffff8333);
    __asm__ volatile(".insn r 0x0b, 7, 0x28, %0, %1, %2" : "=r"(v), "+r"(p) : "r"(2));
    tst_check("p.lhu.rpi", v, 0x8333);
    __asm__ volatile(".insn r 0x0b, 7, 0x00, %0, %1, %2" : "=r"(v), "+r"(p) : "r"(1));
    tst_check("p.lb.rpi", v, 0x44);
    __asm__ volatile(".insn r 0x0b, 7, 0x20, %0, %1, %2" : "=r"(v), "+r"(p) : "r"(1));
    tst_check("p.lbu.rpi", v, 0x44);
    p = (uint32_t)(uintptr_t)mem;
    __asm__ volatile(".insn r 0x03, 7, 0x10, %0, %1, %2" : "=r"(v) : "r"(p), "r"(12));
    tst_check("p.lw.rr", v, 0x44444444);
    __asm__ volatile(".insn r 0x03, 7, 0x08, %0, %1, %2" : "=r"(v) : "r"(p), "r"(10));
    tst_check("p.lh.rr", v, 0xffff8333);
    __asm__ volatile(".insn r 0x03, 7, 0x20, %0, %1, %2" : "=r"(v) : "r"(p), "r"(11));
    tst_check("p.lbu.rr", v, 0x83);
    __asm__ volatile(".insn r 0x03, 7, 0x00, %0, %1, %2" : "=r"(v) : "r"(p), "r"(11));
    tst_check("p.lb.rr", v, 0xffffff83);
    __asm__ volatile(".insn r 0x03, 7, 0x28, %0, %1, %2" : "=r"(v) : "r"(p), "r"(10));
    tst_check("p.lhu.rr", v, 0x8333);
    p = (uint32_t)(uintptr_t)(mem + 4);
    __asm__ volatile(".insn s 0x2b, 2, %1, 4(%0)" : "+r"(p) : "r"(0xa5a5a5a5) : "memory");
    tst_check("p.sw.pi", mem[4], 0xa5a5a5a5);
    tst_check("p.sw.pi.base", p, (uint32_t)(uintptr_t)(mem + 5));
    __asm__ volatile(".insn s 0x2b, 1, %1, 2(%0)" : "+r"(p) : "r"(0x1234) : "memory");
    __asm__ volatile(".insn s 0x2b, 0, %1, 1(%0)" : "+r"(p) : "r"(0x56) : "memory");
    __asm__ volatile(".insn s 0x2b, 0, %1, 1(%0)" : "+r"(p) : "r"(0x78) : "memory");
    tst_check("p.sh.sb.pi", mem[5], 0x78561234);
    __asm__ volatile(".insn r 0x2b, 6, 0, %2, %0, %1" : "+r"(p) : "r"(0xbeef), "r"(4) : "memory");
    tst_check("p.sw.rpi", mem[6], 0xbeef);
    tst_check("p.sw.rpi.base", p, (uint32_t)(uintptr_t)(mem + 7));
    __asm__ volatile(".insn r 0x2b, 5, 0, %2, %0, %1" : "+r"(p) : "r"(0x7777), "r"(2) : "memory");
    __asm__ volatile(".insn r 0x2b, 4, 0, %2, %0, %1" : "+r"(p) : "r"(0x66), "r"(1) : "memory");
    tst_check("p.sh.sb.rpi", mem[7], 0x00667777);
    p = (uint32_t)(uintptr_t)mem;
    __asm__ volatile(".insn r 0x23, 6, 0, %2, %0, %1" : : "r"(p), "r"(0x99), "r"(16) : "memory");
    __asm__ volatile(".insn r 0x23, 5, 0, %2, %0, %1" : : "r"(p), "r"(0x88), "r"(18) : "memory");
    __asm__ volatile(".insn r 0x23, 4, 0, %2, %0, %1" : : "r"(p), "r"(0x77), "r"(19) : "memory");
    tst_check("p.sw.sh.sb.rr", mem[4], 0x77880099);
    __asm__ volatile(".insn i 0x03, 6, %0, %1, 12" : "=r"(v) : "r"(p));
    tst_check("p.elw.memory", v, 0x44444444);
  }
  /* immediate branches */
  {
    uint32_t t;
    __asm__ volatile(".insn b 0x63, 2, %1, x5, 1f\n li %0, 0\n j 2f\n1: li %0, 1\n2:"
                     : "=r"(t)
                     : "r"(5));
    tst_check("p.beqimm", t, 1);
    __asm__ volatile(".insn b 0x63, 2, %1, x31, 1f\n li %0, 0\n j 2f\n1: li %0, 1\n2:"
                     : "=r"(t)
                     : "r"(-1));
    tst_check("p.beqimm.neg", t, 1);
    __asm__ volatile(".insn b 0x63, 3, %1, x5, 1f\n li %0, 0\n j 2f\n1: li %0, 1\n2:"
                     : "=r"(t)
                     : "r"(5));
    tst_check("p.bneimm", t, 0);
  }
  /* hardware loops */
  {
    uint32_t t;
    __asm__ volatile(
        ".option push\n .option norvc\n li %0, 0\n"
        ".insn i 0x7b, 5, x0, x4, 10\n" /* lp.setupi 0, 10, end = pc + 8 */
        "addi %0, %0, 1\n addi %0, %0, 2\n .option pop"
        : "=&r"(t));
    tst_check("lp.setupi", t, 30);
    __asm__ volatile(
        ".option push\n .option norvc\n li %0, 0\n li t0, 7\n"
        ".insn i 0x7b, 4, x0, t0, 4\n" /* lp.setup 0, t0, end = pc + 8 */
        "addi %0, %0, 1\n addi %0, %0, 2\n .option pop"
        : "=&r"(t)
        :
        : "t0");
    tst_check("lp.setup", t, 21);
    __asm__ volatile(
        ".option push\n .option norvc\n li %0, 0\n li t0, 3\n"
        ".insn i 0x7b, 0, x1, x0, 6\n"  /* lp.starti 1, pc + 12 */
        ".insn i 0x7b, 1, x1, x0, 16\n" /* lp.endi 1, pc + 32 */
        ".insn i 0x7b, 2, x1, t0, 0\n"  /* lp.count 1, t0 */
        "li t1, 4\n"                    /* outer body starts here */
        ".insn i 0x7b, 4, x0, t1, 6\n"  /* lp.setup 0, t1, end = pc + 12 */
        "addi %0, %0, 1\n addi %0, %0, 1\n addi %0, %0, 1\n"
        "addi %0, %0, 100\n"           /* last of the outer body */
        ".insn i 0x7b, 3, x0, x0, 2\n" /* lp.counti 0, 2 (not looping: no end set) */
        ".option pop"
        : "=&r"(t)
        :
        : "t0", "t1");
    tst_check("lp.nested", t, 3 * (4 * 3 + 100));
  }
  return tst_done();
}
