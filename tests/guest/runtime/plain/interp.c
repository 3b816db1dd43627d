/* Plain RV32IM cross-check: a small stack-machine bytecode interpreter running three
 * programs (iterative Fibonacci, a prime count by trial division, Collatz lengths). */
#include "rt/rt.h"

enum { PUSH, LOAD, STORE, ADD, SUB, MUL, DIV, MOD, LT, JMP, JZ, PRINT, HALT, DUP, DROP };

static const char* const op_names[] = {"push", "load",  "store", "add", "sub",
                                       "mul",  "div",   "mod",   "lt",  "jmp",
                                       "jz",   "print", "halt",  "dup", "drop"};

typedef struct {
  int32_t stack[64];
  int sp;
  int32_t vars[8];
  uint32_t steps;
} vm_t;

static int run(vm_t* vm, const int32_t* code, int trace) {
  int pc = 0;
  for (;;) {
    int32_t op = code[pc++];
    vm->steps++;
    if (trace) rt_printf("  %3d %s\n", pc - 1, op_names[op]);
    int32_t a, b;
    switch (op) {
      case PUSH:
        vm->stack[vm->sp++] = code[pc++];
        break;
      case LOAD:
        vm->stack[vm->sp++] = vm->vars[code[pc++]];
        break;
      case STORE:
        vm->vars[code[pc++]] = vm->stack[--vm->sp];
        break;
      case DUP:
        vm->stack[vm->sp] = vm->stack[vm->sp - 1];
        vm->sp++;
        break;
      case DROP:
        vm->sp--;
        break;
      case ADD:
      case SUB:
      case MUL:
      case DIV:
      case MOD:
      case LT:
        b = vm->stack[--vm->sp];
        a = vm->stack[--vm->sp];
        vm->stack[vm->sp++] = op == ADD   ? a + b
                              : op == SUB ? a - b
                              : op == MUL ? a * b
                              : op == DIV ? a / b
                              : op == MOD ? a % b
                                          : a < b;
        break;
      case JMP:
        pc = code[pc];
        break;
      case JZ:
        a = vm->stack[--vm->sp];
        pc = a ? pc + 1 : code[pc];
        break;
      case PRINT:
        rt_printf("%d\n", vm->stack[--vm->sp]);
        break;
      case HALT:
        return vm->sp;
      default:
        rt_printf("bad op %d\n", op);
        return -1;
    }
  }
}

/* Programs assembled from (labels resolved to code indices):
 * fib:     PUSH 0 STORE 0 PUSH 1 STORE 1 PUSH 40 STORE 2
 *   loop:  LOAD 2 JZ done LOAD 0 LOAD 1 ADD LOAD 1 STORE 0 STORE 1 LOAD 2 PUSH 1 SUB STORE 2
 *          JMP loop
 *   done:  LOAD 0 PRINT HALT
 * primes:  PUSH 0 STORE 0 PUSH 2 STORE 1
 *   outer: LOAD 1 PUSH 3000 LT JZ end PUSH 2 STORE 2
 *   inner: LOAD 2 LOAD 2 MUL LOAD 1 PUSH 1 ADD LT JZ prime LOAD 1 LOAD 2 MOD JZ next
 *          LOAD 2 PUSH 1 ADD STORE 2 JMP inner
 *   prime: LOAD 0 PUSH 1 ADD STORE 0
 *   next:  LOAD 1 PUSH 1 ADD STORE 1 JMP outer
 *   end:   LOAD 0 PRINT HALT
 * collatz: PUSH 1 STORE 0 PUSH 0 STORE 3 PUSH 0 STORE 4
 *   outer: LOAD 0 PUSH 300 LT JZ end LOAD 0 STORE 1 PUSH 0 STORE 2
 *   chain: PUSH 1 LOAD 1 LT JZ chained LOAD 1 PUSH 2 MOD JZ even
 *          LOAD 1 PUSH 3 MUL PUSH 1 ADD STORE 1 JMP step
 *   even:  LOAD 1 PUSH 2 DIV STORE 1
 *   step:  LOAD 2 PUSH 1 ADD STORE 2 JMP chain
 *   chained: LOAD 3 LOAD 2 LT JZ next LOAD 2 STORE 3 LOAD 0 STORE 4
 *   next:  LOAD 0 PUSH 1 ADD STORE 0 JMP outer
 *   end:   LOAD 4 PRINT LOAD 3 PRINT HALT
 */
static const int32_t fib[] = {PUSH,  0,    STORE, 0,     PUSH, 1,     STORE, 1,    PUSH,  40,
                              STORE, 2,    LOAD,  2,     JZ,   36,    LOAD,  0,    LOAD,  1,
                              ADD,   LOAD, 1,     STORE, 0,    STORE, 1,     LOAD, 2,     PUSH,
                              1,     SUB,  STORE, 2,     JMP,  12,    LOAD,  0,    PRINT, HALT};
static const int32_t primes[] = {
    PUSH, 0,    STORE, 0,     PUSH,  2,    STORE, 1,    LOAD, 1,   PUSH,  3000,  LT,   JZ,
    64,   PUSH, 2,     STORE, 2,     LOAD, 2,     LOAD, 2,    MUL, LOAD,  1,     PUSH, 1,
    ADD,  LT,   JZ,    48,    LOAD,  1,    LOAD,  2,    MOD,  JZ,  55,    LOAD,  2,    PUSH,
    1,    ADD,  STORE, 2,     JMP,   19,   LOAD,  0,    PUSH, 1,   ADD,   STORE, 0,    LOAD,
    1,    PUSH, 1,     ADD,   STORE, 1,    JMP,   8,    LOAD, 0,   PRINT, HALT};
static const int32_t collatz[] = {
    PUSH,  1,    STORE, 0,    PUSH,  0,    STORE, 3,     PUSH,  0,   STORE, 4,     LOAD,
    0,     PUSH, 300,   LT,   JZ,    93,   LOAD,  0,     STORE, 1,   PUSH,  0,     STORE,
    2,     PUSH, 1,     LOAD, 1,     LT,   JZ,    69,    LOAD,  1,   PUSH,  2,     MOD,
    JZ,    53,   LOAD,  1,    PUSH,  3,    MUL,   PUSH,  1,     ADD, STORE, 1,     JMP,
    60,    LOAD, 1,     PUSH, 2,     DIV,  STORE, 1,     LOAD,  2,   PUSH,  1,     ADD,
    STORE, 2,    JMP,   27,   LOAD,  3,    LOAD,  2,     LT,    JZ,  84,    LOAD,  2,
    STORE, 3,    LOAD,  0,    STORE, 4,    LOAD,  0,     PUSH,  1,   ADD,   STORE, 0,
    JMP,   12,   LOAD,  4,    PRINT, LOAD, 3,     PRINT, HALT};

int main(void) {
  static const int32_t tiny[] = {PUSH, 6, PUSH, 7, MUL, PRINT, HALT};
  vm_t vm = {{0}, 0, {0}, 0};
  rt_printf("trace of tiny:\n");
  run(&vm, tiny, 1);
  const int32_t* progs[] = {fib, primes, collatz};
  const char* names[] = {"fib(40)", "primes<3000", "collatz<300"};
  for (int i = 0; i < 3; i++) {
    vm_t v = {{0}, 0, {0}, 0};
    rt_printf("%s:\n", names[i]);
    int left = run(&v, progs[i], 0);
    rt_printf("steps %u stack %d\n", v.steps, left);
    if (left != 0) return 2;
  }
  return 42;
}
