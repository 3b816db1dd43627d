// Tests of the host backend of rt/rt.h: fork with 1..8 cores, barriers, DMA 1D/2D, the
// out-of-bounds error messages, L3 reads from RT_L3_IMAGE, allocators, regions, printf.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "rt/rt.h"
#include "rt/rt_host.h"

extern "C" {
#include "format.h"
}

namespace {

// ---- fork and barrier ----------------------------------------------------------------

struct ForkJob {
  int n = 0;
  int ids[RT_MAX_CORES];
  int sizes[RT_MAX_CORES];
  std::atomic<int> arrived{0};
  std::atomic<int> errors{0};
  int phases = 0;
};

void ForkBody(void* arg) {
  ForkJob* j = static_cast<ForkJob*>(arg);
  int core = rt_core_id();
  j->ids[core] = core;
  j->sizes[core] = rt_nb_cores();
  for (int p = 1; p <= j->phases; p++) {
    j->arrived.fetch_add(1);
    rt_team_barrier();
    // Everybody has arrived p times before anybody passes barrier p.
    if (j->arrived.load() < p * j->n) j->errors.fetch_add(1);
    rt_team_barrier();
  }
}

void ForkOnCluster(void* arg) {
  ForkJob* j = static_cast<ForkJob*>(arg);
  rt_team_fork(j->n, ForkBody, j);
}

TEST(RtHostFork, EveryTeamSizeRunsEachCoreOnceWithItsId) {
  for (int n = 1; n <= RT_MAX_CORES; n++) {
    ForkJob j;
    j.n = n;
    j.phases = 20;
    for (int c = 0; c < RT_MAX_CORES; c++) j.ids[c] = j.sizes[c] = -1;
    rt_cluster_call(ForkOnCluster, &j);
    for (int c = 0; c < RT_MAX_CORES; c++) {
      EXPECT_EQ(j.ids[c], c < n ? c : -1) << "n=" << n << " core " << c;
      EXPECT_EQ(j.sizes[c], c < n ? n : -1) << "n=" << n << " core " << c;
    }
    EXPECT_EQ(j.errors.load(), 0) << "n=" << n;
    EXPECT_EQ(j.arrived.load(), n * j.phases);
  }
}

TEST(RtHostFork, IdentityOnFcAndCluster) {
  EXPECT_TRUE(rt_is_fc());
  EXPECT_EQ(rt_core_id(), -1);
  EXPECT_EQ(rt_nb_cores(), 1);
  static int seen[3];
  rt_cluster_call(
      [](void*) {
        seen[0] = rt_core_id();
        seen[1] = rt_nb_cores();
        seen[2] = rt_is_fc();
      },
      nullptr);
  EXPECT_EQ(seen[0], 0);
  EXPECT_EQ(seen[1], 1);
  EXPECT_EQ(seen[2], 0);
}

TEST(RtHostFork, AsyncCallOverlapsTheFc) {
  static std::atomic<int> flag{0};
  flag = 0;
  rt_cluster_call_async(
      [](void*) {
        while (flag.load() == 0) {
        }
        flag = 2;
      },
      nullptr);
  flag = 1;  // the cluster waits for the FC: only possible if the call did not block
  rt_cluster_wait();
  EXPECT_EQ(flag.load(), 2);
}

// ---- allocators ------------------------------------------------------------------------

TEST(RtHostAlloc, L1HeapHasTheGap8Size) {
  rt_l1_free_all();
  char* a = static_cast<char*>(rt_l1_alloc(RT_L1_HEAP_SIZE));
  ASSERT_NE(a, nullptr);
  EXPECT_EQ(rt_l1_alloc(1), nullptr);
  char* base = static_cast<char*>(rt_host_l1_base());
  EXPECT_EQ(a + RT_L1_HEAP_SIZE, base + RT_L1_SIZE);
  rt_l1_free_all();
  EXPECT_EQ(rt_l1_alloc(RT_L1_HEAP_SIZE + 1), nullptr);
  char* b = static_cast<char*>(rt_l1_alloc(3));
  char* c = static_cast<char*>(rt_l1_alloc(3));
  EXPECT_EQ(b, a);
  EXPECT_EQ(c, a + 8);  // 8-byte granules
  rt_l1_free_all();
}

TEST(RtHostAlloc, L2HeapIsTheArena) {
  rt_host_l2_free_all();
  void* a = rt_l2_alloc(RT_L2_SIZE);
  EXPECT_EQ(a, rt_host_l2_base());
  EXPECT_EQ(rt_l2_alloc(8), nullptr);
  rt_host_l2_free_all();
}

// ---- DMA -------------------------------------------------------------------------------

struct DmaJob {
  uint8_t* l2;
  uint8_t* l2_out;
  uint8_t* l1;
  uint32_t size, stride, line;
};

void Dma2dOnCluster(void* arg) {
  DmaJob* j = static_cast<DmaJob*>(arg);
  rt_dma_id_t a = rt_dma_l2_to_l1_2d(j->l1, j->l2, j->size, j->stride, j->line);
  rt_dma_wait(a);
  rt_dma_id_t b = rt_dma_l1_to_l2_2d(j->l2_out, j->l1, j->size, j->stride, j->line);
  rt_dma_wait(b);
}

TEST(RtHostDma, TwoDimensionalGatherAndScatter) {
  rt_host_l2_free_all();
  rt_l1_free_all();
  const uint32_t kL2 = 200 * 1024;
  DmaJob j;
  j.l2 = static_cast<uint8_t*>(rt_l2_alloc(kL2));
  j.l2_out = static_cast<uint8_t*>(rt_l2_alloc(kL2));
  j.l1 = static_cast<uint8_t*>(rt_l1_alloc(40000));
  ASSERT_TRUE(j.l2 && j.l2_out && j.l1);
  for (uint32_t i = 0; i < kL2; i++) j.l2[i] = static_cast<uint8_t>(i * 31 + (i >> 8));
  struct Case {
    uint32_t size, stride, line;
  };
  for (Case c : {Case{4096, 128, 64}, Case{1000, 300, 96}, Case{1024, 40000, 256},
                 Case{36 * 1024, 1536, 1024}, Case{500, 4096, 1024}, Case{777, 10, 10}}) {
    std::memset(j.l2_out, 0xAB, kL2);
    j.size = c.size;
    j.stride = c.stride;
    j.line = c.line;
    rt_cluster_call(Dma2dOnCluster, &j);
    for (uint32_t k = 0; k < c.size; k++) {
      uint32_t src = (k / c.line) * c.stride + k % c.line;
      ASSERT_EQ(j.l1[k], j.l2[src]) << "gather k=" << k << " line=" << c.line;
      ASSERT_EQ(j.l2_out[src], j.l2[src]) << "scatter k=" << k << " line=" << c.line;
    }
    // Bytes between the lines are untouched by the scatter.
    if (c.stride > c.line) {
      EXPECT_EQ(j.l2_out[c.line], 0xAB);
    }
  }
  rt_host_l2_free_all();
  rt_l1_free_all();
}

struct OobJob {
  void* l1;
  const void* l2;
  uint32_t size, stride, line;
};

void OobOnCluster(void* arg) {
  OobJob* j = static_cast<OobJob*>(arg);
  if (j->line) {
    rt_dma_wait(rt_dma_l2_to_l1_2d(j->l1, j->l2, j->size, j->stride, j->line));
  } else {
    rt_dma_wait(rt_dma_l2_to_l1(j->l1, j->l2, j->size));
  }
}

class RtHostDmaDeath : public ::testing::Test {
 protected:
  void SetUp() override { GTEST_FLAG_SET(death_test_style, "threadsafe"); }
};

TEST_F(RtHostDmaDeath, L2SideOutsideTheArenaNamesTheTransfer) {
  static uint8_t not_l2[64];
  OobJob j{rt_host_l1_base(), not_l2, 64, 0, 0};
  EXPECT_EXIT(rt_cluster_call(OobOnCluster, &j), ::testing::ExitedWithCode(3),
              "rt error: rt_dma_l2_to_l1: the L2 side is outside the L2 arena \\(l1=0x[0-9a-f]+ "
              "l2=0x[0-9a-f]+ size=64\\)");
}

TEST_F(RtHostDmaDeath, L1SideOverrunsTheArena) {
  char* l1_end = static_cast<char*>(rt_host_l1_base()) + RT_L1_SIZE;
  OobJob j{l1_end - 16, rt_host_l2_base(), 32, 0, 0};
  EXPECT_EXIT(rt_cluster_call(OobOnCluster, &j), ::testing::ExitedWithCode(3),
              "rt_dma_l2_to_l1: the L1 side is outside the L1 arena .*size=32\\)");
}

TEST_F(RtHostDmaDeath, TwoDimensionalExtentPastTheL2Arena) {
  // 4 lines of 256 B, 200000 B apart: the last line starts 600000 B in, past 512 KB.
  OobJob j{rt_host_l1_base(), rt_host_l2_base(), 1024, 200000, 256};
  EXPECT_EXIT(rt_cluster_call(OobOnCluster, &j), ::testing::ExitedWithCode(3),
              "rt_dma_l2_to_l1_2d: the L2 side is outside the L2 arena .*size=1024 "
              "stride=200000 line=256\\)");
}

TEST_F(RtHostDmaDeath, DmaFromTheFcIsAnError) {
  EXPECT_EXIT(rt_dma_l2_to_l1(rt_host_l1_base(), rt_host_l2_base(), 4),
              ::testing::ExitedWithCode(3), "not reachable from the FC");
}

TEST_F(RtHostDmaDeath, WaitingTwiceIsAnError) {
  EXPECT_EXIT(rt_cluster_call(
                  [](void*) {
                    rt_dma_id_t id = rt_dma_l2_to_l1(rt_host_l1_base(), rt_host_l2_base(), 4);
                    rt_dma_wait(id);
                    rt_dma_wait(id);
                  },
                  nullptr),
              ::testing::ExitedWithCode(3), "rt_dma_wait: id [0-9]+ is not a transfer in flight");
}

// ---- L3 --------------------------------------------------------------------------------

std::string WriteImage(const std::vector<uint8_t>& bytes) {
  std::string path = ::testing::TempDir() + "rt_host_test_l3.bin";
  FILE* f = std::fopen(path.c_str(), "wb");
  EXPECT_NE(f, nullptr);
  std::fwrite(bytes.data(), 1, bytes.size(), f);
  std::fclose(f);
  return path;
}

TEST(RtHostL3, ReadsTheImageAndZerosPastItsEnd) {
  std::vector<uint8_t> img(300000);
  for (size_t i = 0; i < img.size(); i++) img[i] = static_cast<uint8_t>(i ^ (i >> 8));
  std::string path = WriteImage(img);
  setenv("RT_L3_IMAGE", path.c_str(), 1);
  rt_host_l3_reset();
  rt_host_l2_free_all();
  uint8_t* l2 = static_cast<uint8_t*>(rt_l2_alloc(4096));
  rt_l3_read(l2, 123456, 4096);
  for (int i = 0; i < 4096; i++) ASSERT_EQ(l2[i], img[123456 + i]) << i;
  rt_l3_id_t a = rt_l3_read_async(l2, img.size() - 100, 200);
  rt_l3_wait(a);
  for (int i = 0; i < 100; i++) ASSERT_EQ(l2[i], img[img.size() - 100 + i]);
  for (int i = 100; i < 200; i++) ASSERT_EQ(l2[i], 0) << "past the image";
  unsetenv("RT_L3_IMAGE");
  rt_host_l3_reset();
  std::memset(l2, 1, 16);
  rt_l3_read(l2, 0, 16);
  for (int i = 0; i < 16; i++) EXPECT_EQ(l2[i], 0) << "no image: zeros";
  rt_host_l2_free_all();
}

TEST(RtHostL3Death, OutsideTheHyperRamIsAnError) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(rt_l3_read(rt_host_l2_base(), 8 * 1024 * 1024 - 4, 8), ::testing::ExitedWithCode(3),
              "rt_l3_read: the L3 side is outside the 8 MB HyperRAM");
}

TEST(RtHostL3Death, MissingImageFileIsAnError) {
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        setenv("RT_L3_IMAGE", "/nonexistent/l3.bin", 1);
        rt_host_l3_reset();
        rt_l3_read(rt_host_l2_base(), 0, 8);
      },
      ::testing::ExitedWithCode(3), "RT_L3_IMAGE: cannot open '/nonexistent/l3.bin'");
}

// ---- regions and printf ----------------------------------------------------------------

TEST(RtHostRegions, BeginsAreCountedPerRegion) {
  for (int i = 0; i < 3; i++) {
    rt_region_begin(77, "layer77");
    rt_region_end(77);
  }
  int found = 0;
  for (int i = 0; i < rt_host_region_count(); i++) {
    int id;
    const char* name;
    uint32_t begins;
    ASSERT_TRUE(rt_host_region_info(i, &id, &name, &begins));
    if (id == 77) {
      found = 1;
      EXPECT_STREQ(name, "layer77");
      EXPECT_EQ(begins, 3u);
    }
  }
  EXPECT_TRUE(found);
}

void PutString(char c, void* ctx) {
  static_cast<std::string*>(ctx)->push_back(c);
}

std::string Format(const char* fmt, ...) {
  std::string out;
  va_list ap;
  va_start(ap, fmt);
  rt_vformat(PutString, &out, fmt, ap);
  va_end(ap);
  return out;
}

TEST(RtFormat, SubsetMatchesPrintf) {
  EXPECT_EQ(Format("%d|%i|%u|%x|%X", -42, 7, 4000000000u, 0xbeefu, 0xbeefu),
            "-42|7|4000000000|beef|BEEF");
  EXPECT_EQ(Format("[%5d][%-5d][%05d][%05d]", 42, 42, 42, -42), "[   42][42   ][00042][-0042]");
  EXPECT_EQ(Format("%s|%5s|%-3s|%c|%%", "ab", "ab", "ab", 'z'), "ab|   ab|ab |z|%");
  EXPECT_EQ(Format("%ld %lld %llx", -5L, -1234567890123LL, 0x123456789abULL),
            "-5 -1234567890123 123456789ab");
  EXPECT_EQ(Format("%d", INT32_MIN), "-2147483648");
  EXPECT_EQ(Format("%08x", 0u), "00000000");
  EXPECT_EQ(Format("%q"), "%q");
}

}  // namespace
