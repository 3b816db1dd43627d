/* RV32IMC + Zicsr: every instruction against hand-computed results. Compressed forms are
 * written with their c. mnemonics on fixed registers. Exit status = number of failures. */
#include "tst.h"

#define RR(op, a, b)                                                          \
  ({                                                                          \
    uint32_t r_;                                                              \
    __asm__ volatile(op " %0, %1, %2" : "=r"(r_) : "r"(a), "r"(b));            \
    r_;                                                                       \
  })
#define RI(op, a, imm)                                                        \
  ({                                                                          \
    uint32_t r_;                                                              \
    __asm__ volatile(op " %0, %1, %2" : "=r"(r_) : "r"(a), "i"(imm));          \
    r_;                                                                       \
  })
#define C2(op, a, b)                                                          \
  ({                                                                          \
    register uint32_t x_ __asm__("s0") = (a);                                 \
    register uint32_t y_ __asm__("s1") = (b);                                 \
    __asm__ volatile(op " s0, s1" : "+r"(x_) : "r"(y_));                       \
    x_;                                                                       \
  })
#define C1(op, a, imm)                                                        \
  ({                                                                          \
    register uint32_t x_ __asm__("s0") = (a);                                 \
    __asm__ volatile(op " s0, %1" : "+r"(x_) : "i"(imm));                      \
    x_;                                                                       \
  })
#define BR(op, a, b)                                                          \
  ({                                                                          \
    uint32_t t_ = 0;                                                          \
    __asm__ volatile(op " %1, %2, 1f\n li %0, 0\n j 2f\n1: li %0, 1\n2:"       \
                     : "=r"(t_) : "r"(a), "r"(b));                            \
    t_;                                                                       \
  })

static volatile uint8_t buf[16] __attribute__((aligned(4))) = {
    0x81, 0x82, 0x83, 0x84, 0x05, 0x06, 0x07, 0x88, 1, 2, 3, 4, 5, 6, 7, 8};

int main(void) {
  uint32_t m1 = 0xffffffffu, big = 0x80000000u;
  /* ALU register-register */
  tst_check("add", RR("add", 5, 7), 12);
  tst_check("sub", RR("sub", 5, 7), 0xfffffffe);
  tst_check("sll", RR("sll", 3, 33), 6);
  tst_check("slt", RR("slt", m1, 1), 1);
  tst_check("sltu", RR("sltu", m1, 1), 0);
  tst_check("xor", RR("xor", 0xf0f0, 0xff00), 0x0ff0);
  tst_check("srl", RR("srl", big, 31), 1);
  tst_check("sra", RR("sra", big, 31), 0xffffffff);
  tst_check("or", RR("or", 0xf0, 0x0f), 0xff);
  tst_check("and", RR("and", 0xf0, 0x3c), 0x30);
  /* ALU immediate */
  tst_check("addi", RI("addi", 5, -7), 0xfffffffe);
  tst_check("slti", RI("slti", m1, 0), 1);
  tst_check("sltiu", RI("sltiu", 5, -1), 1);
  tst_check("xori", RI("xori", 0xff, -1), 0xffffff00);
  tst_check("ori", RI("ori", 0x100, 0x0ff), 0x1ff);
  tst_check("andi", RI("andi", 0x1ff, 0x0f0), 0x0f0);
  tst_check("slli", RI("slli", 1, 31), big);
  tst_check("srli", RI("srli", big, 4), 0x08000000);
  tst_check("srai", RI("srai", big, 4), 0xf8000000);
  {
    uint32_t r;
    __asm__ volatile("lui %0, 0xabcde" : "=r"(r));
    tst_check("lui", r, 0xabcde000);
    uint32_t pc1, pc2;
    __asm__ volatile("auipc %0, 0\n auipc %1, 1" : "=r"(pc1), "=r"(pc2));
    tst_check("auipc", pc2 - pc1, 0x1004);
  }
  /* branches */
  tst_check("beq", BR("beq", 3, 3) * 2 + BR("beq", 3, 4), 2);
  tst_check("bne", BR("bne", 3, 4) * 2 + BR("bne", 3, 3), 2);
  tst_check("blt", BR("blt", m1, 0) * 2 + BR("blt", 0, m1), 2);
  tst_check("bge", BR("bge", 0, m1) * 2 + BR("bge", m1, 0), 2);
  tst_check("bltu", BR("bltu", 0, m1) * 2 + BR("bltu", m1, 0), 2);
  tst_check("bgeu", BR("bgeu", m1, 0) * 2 + BR("bgeu", 0, m1), 2);
  /* jumps */
  {
    uint32_t link, here;
    __asm__ volatile(".option push\n .option norvc\n jal %0, 1f\n nop\n1: auipc %1, 0\n .option pop" : "=r"(link), "=r"(here));
    tst_check("jal", here - link, 4);
    uint32_t l2;
    __asm__ volatile("la t0, 1f\n jalr %0, 0(t0)\n nop\n1:" : "=r"(l2) : : "t0");
    tst_check("jalr", l2 != 0, 1);
  }
  /* loads and stores */
  {
    volatile uint8_t* p = buf;
    tst_check("lb", (uint32_t)(int32_t)(int8_t)p[0], 0xffffff81);
    uint32_t r;
    __asm__ volatile("lb %0, 0(%1)" : "=r"(r) : "r"(p));
    tst_check("lb.asm", r, 0xffffff81);
    __asm__ volatile("lbu %0, 0(%1)" : "=r"(r) : "r"(p));
    tst_check("lbu", r, 0x81);
    __asm__ volatile("lh %0, 0(%1)" : "=r"(r) : "r"(p));
    tst_check("lh", r, 0xffff8281);
    __asm__ volatile("lhu %0, 2(%1)" : "=r"(r) : "r"(p));
    tst_check("lhu", r, 0x8483);
    __asm__ volatile("lw %0, 4(%1)" : "=r"(r) : "r"(p));
    tst_check("lw", r, 0x88070605);
    __asm__ volatile("lw %0, 1(%1)" : "=r"(r) : "r"(p));
    tst_check("lw.misaligned", r, 0x05848382);
    __asm__ volatile("sb %1, 8(%0)" : : "r"(p), "r"(0x1ff) : "memory");
    __asm__ volatile("sh %1, 10(%0)" : : "r"(p), "r"(0x12345) : "memory");
    __asm__ volatile("lw %0, 8(%1)" : "=r"(r) : "r"(p));
    tst_check("sb.sh", r, 0x234502ff);
    __asm__ volatile("sw %1, 12(%0)" : : "r"(p), "r"(0xdeadbeef) : "memory");
    __asm__ volatile("lw %0, 12(%1)" : "=r"(r) : "r"(p));
    tst_check("sw", r, 0xdeadbeef);
  }
  /* M */
  tst_check("mul", RR("mul", 0x10001, 0x10001), 0x00020001);
  tst_check("mulh", RR("mulh", m1, m1), 0);
  tst_check("mulh2", RR("mulh", big, big), 0x40000000);
  tst_check("mulhsu", RR("mulhsu", m1, m1), 0xffffffff);
  tst_check("mulhu", RR("mulhu", m1, m1), 0xfffffffe);
  tst_check("div", RR("div", (uint32_t)-7, 2), (uint32_t)-3);
  tst_check("div0", RR("div", 7, 0), 0xffffffff);
  tst_check("divovf", RR("div", big, m1), big);
  tst_check("divu", RR("divu", m1, 2), 0x7fffffff);
  tst_check("divu0", RR("divu", 7, 0), 0xffffffff);
  tst_check("rem", RR("rem", (uint32_t)-7, 2), (uint32_t)-1);
  tst_check("rem0", RR("rem", 7, 0), 7);
  tst_check("removf", RR("rem", big, m1), 0);
  tst_check("remu", RR("remu", 7, 3), 1);
  tst_check("remu0", RR("remu", 7, 0), 7);
  /* Zicsr on mscratch */
  {
    uint32_t a, b, c, d;
    __asm__ volatile(
        "csrw mscratch, %4\n csrrs %0, mscratch, %5\n csrrc %1, mscratch, %6\n"
        "csrrwi %2, mscratch, 5\n csrrsi %3, mscratch, 2\n"
        : "=&r"(a), "=&r"(b), "=&r"(c), "=&r"(d)
        : "r"(0x10), "r"(0x3), "r"(0x11));
    uint32_t e;
    __asm__ volatile("csrrci %0, mscratch, 1\n csrr %0, mscratch" : "=r"(e));
    tst_check("csrrs", a, 0x10);
    tst_check("csrrc", b, 0x13);
    tst_check("csrrwi", c, 0x02);
    tst_check("csrrsi", d, 5);
    tst_check("csrrci", e, 6);
    uint32_t h;
    __asm__ volatile("csrr %0, mhartid" : "=r"(h));
    tst_check("mhartid.fc", h >> 5 != 0, 1);
  }
  /* RVC */
  tst_check("c.add", C2("c.add", 5, 7), 12);
  tst_check("c.sub", C2("c.sub", 5, 7), 0xfffffffe);
  tst_check("c.xor", C2("c.xor", 0xf0, 0xff), 0x0f);
  tst_check("c.or", C2("c.or", 0xf0, 0x0f), 0xff);
  tst_check("c.and", C2("c.and", 0xf0, 0x3c), 0x30);
  tst_check("c.mv", C2("c.mv", 5, 9), 9);
  tst_check("c.addi", C1("c.addi", 5, -3), 2);
  tst_check("c.li", C1("c.li", 99, -5), 0xfffffffb);
  tst_check("c.lui", C1("c.lui", 0, 0x1f), 0x1f000);
  tst_check("c.slli", C1("c.slli", 3, 4), 48);
  tst_check("c.srli", C1("c.srli", big, 3), 0x10000000);
  tst_check("c.srai", C1("c.srai", big, 3), 0xf0000000);
  tst_check("c.andi", C1("c.andi", 0xff, -16), 0xf0);
  {
    register uint32_t p __asm__("s0") = (uint32_t)(uintptr_t)buf;
    register uint32_t v __asm__("s1");
    __asm__ volatile("c.lw s1, 12(s0)" : "=r"(v) : "r"(p));
    tst_check("c.lw", v, 0xdeadbeef);
    v = 0x01020304;
    __asm__ volatile("c.sw s1, 4(s0)" : : "r"(p), "r"(v) : "memory");
    tst_check("c.sw", *(volatile uint32_t*)(buf + 4), 0x01020304);
    uint32_t r1, r2;
    __asm__ volatile(
        "addi sp, sp, -16\n c.swsp %2, 8(sp)\n c.lwsp %0, 8(sp)\n c.addi4spn %1, sp, 16\n"
        "c.addi16sp sp, 16\n sub %1, %1, sp\n"
        : "=&r"(r1), "=&r"(r2) : "r"(0xcafe) : "memory");
    tst_check("c.swsp.lwsp", r1, 0xcafe);
    tst_check("c.addi4spn.addi16sp", r2, 0);
    uint32_t t;
    __asm__ volatile("li s0, 0\n c.beqz s0, 1f\n li %0, 0\n j 2f\n1: li %0, 1\n2:" : "=r"(t) : : "s0");
    tst_check("c.beqz", t, 1);
    __asm__ volatile("li s0, 1\n c.bnez s0, 1f\n li %0, 0\n j 2f\n1: li %0, 1\n2:" : "=r"(t) : : "s0");
    tst_check("c.bnez", t, 1);
    __asm__ volatile("li %0, 0\n c.j 1f\n li %0, 2\n1: addi %0, %0, 1" : "=&r"(t));
    tst_check("c.j", t, 1);
    __asm__ volatile("mv t1, ra\n c.jal 1f\n1: sub %0, ra, t1\n mv ra, t1" : "=r"(t) : : "t1", "ra");
    tst_check("c.jal", t != 0, 1);
    __asm__ volatile("la t0, 1f\n li %0, 0\n c.jr t0\n li %0, 2\n1: addi %0, %0, 1" : "=&r"(t) : : "t0");
    tst_check("c.jr", t, 1);
    __asm__ volatile("mv t1, ra\n la t0, 1f\n c.jalr t0\n1: auipc %0, 0\n sub %0, %0, ra\n mv ra, t1"
                     : "=r"(t) : : "t0", "t1", "ra");
    tst_check("c.jalr", t, 0);
  }
  return tst_done();
}
