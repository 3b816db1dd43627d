/*
 * L3 (HyperRAM) -> L2 reads on the FC through the uDMA HyperBus RX channel. Requests are
 * queued in software and cut into chunks the channel accepts; the FC moves the queue on
 * whenever it waits (rt_l3_wait, rt_cluster_wait), sleeping in wfi until the next event
 * (a chunk done is one), since nothing here uses interrupts.
 */
#include "internal.h"
#include "rt/rt.h"

#define RT_L3_QUEUE 8             /* requests in flight */
#define RT_UDMA_CHUNK_MAX 0x8000u /* bytes per channel transfer */

typedef struct {
  uint32_t l2;
  uint32_t l3;
  uint32_t remaining;
} rt_l3_req_t;

static rt_l3_req_t queue[RT_L3_QUEUE];
static uint32_t q_tail;      /* requests queued so far (next id) */
static uint32_t q_head;      /* first request with bytes not yet started */
static uint32_t q_done;      /* requests fully transferred */
static uint32_t in_flight;   /* a chunk is on the channel */
static uint32_t flight_last; /* that chunk ends request q_done */

void __rt_l3_pump(void) {
  if (in_flight) {
    if (RT_REG32(RT_UDMA_RX_CFG) & RT_UDMA_CFG_EN) return;
    in_flight = 0;
    if (flight_last) q_done++;
  }
  if (q_head == q_tail) return;
  rt_l3_req_t* r = &queue[q_head % RT_L3_QUEUE];
  uint32_t n = r->remaining < RT_UDMA_CHUNK_MAX ? r->remaining : RT_UDMA_CHUNK_MAX;
  RT_REG32(RT_UDMA_EXT_ADDR) = r->l3;
  RT_REG32(RT_UDMA_RX_ADDR) = r->l2;
  RT_REG32(RT_UDMA_RX_SIZE) = n;
  RT_REG32(RT_UDMA_RX_CFG) = RT_UDMA_CFG_EN;
  r->l2 += n;
  r->l3 += n;
  r->remaining -= n;
  in_flight = 1;
  flight_last = r->remaining == 0;
  if (flight_last) q_head++;
}

rt_l3_id_t rt_l3_read_async(void* l2, uint32_t l3_offset, uint32_t size) {
  if (size == 0) return -1; /* nothing to wait for */
  for (;;) {                /* a full queue has a chunk in flight: its end is an event */
    __rt_l3_pump();
    if (q_tail - q_done < RT_L3_QUEUE) break;
    rt_fc_wait_event();
  }
  rt_l3_req_t* r = &queue[q_tail % RT_L3_QUEUE];
  r->l2 = (uint32_t)(uintptr_t)l2;
  r->l3 = l3_offset;
  r->remaining = size;
  rt_l3_id_t id = (rt_l3_id_t)(q_tail & 0x7FFFFFFFu);
  q_tail++;
  __rt_l3_pump();
  return id;
}

/* Ids count up modulo 2^31; request id is done once q_done has passed it. */
static int l3_done(uint32_t id) {
  return ((q_done - id - 1u) & 0x7FFFFFFFu) < 0x40000000u;
}

void rt_l3_wait(rt_l3_id_t id) {
  if (id < 0) return;
  for (;;) { /* a request not done has a chunk in flight: its end is an event */
    __rt_l3_pump();
    if (l3_done((uint32_t)id)) return;
    rt_fc_wait_event();
  }
}

void rt_l3_read(void* l2, uint32_t l3_offset, uint32_t size) {
  rt_l3_wait(rt_l3_read_async(l2, l3_offset, size));
}

/* Writes go out on the TX channel once the read queue is empty, so the shared external
 * address register is never changed under a read that has not started. */
void rt_l3_write(uint32_t l3_offset, const void* l2, uint32_t size) {
  uint32_t src = (uint32_t)(uintptr_t)l2;
  for (;;) { /* a read in flight ends with an event */
    __rt_l3_pump();
    if (q_done == q_tail && !in_flight) break;
    rt_fc_wait_event();
  }
  while (size) {
    uint32_t n = size < RT_UDMA_CHUNK_MAX ? size : RT_UDMA_CHUNK_MAX;
    RT_REG32(RT_UDMA_EXT_ADDR) = l3_offset;
    RT_REG32(RT_UDMA_TX_ADDR) = src;
    RT_REG32(RT_UDMA_TX_SIZE) = n;
    RT_REG32(RT_UDMA_TX_CFG) = RT_UDMA_CFG_EN;
    while (RT_REG32(RT_UDMA_TX_CFG) & RT_UDMA_CFG_EN) rt_fc_wait_event();
    src += n;
    l3_offset += n;
    size -= n;
  }
}
