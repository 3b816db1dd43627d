// Cost-model constants, measured on gap8-emu. Regenerate with:
//   autotiler calibrate --plans 4 --rounds 2 --graph graphs/dronet.yaml (gap8-emu, 32 runs, 436 samples)
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "autotiler calibrate --plans 4 --rounds 2 --graph graphs/dronet.yaml (gap8-emu, 32 runs, 436 samples)";
t.dma_setup = 175.726;
t.dma_per_byte = 0.122768;
t.dma_per_line = 0.0759;
t.fork = 0;
t.step = 214.994;
t.conv = {
    {5, 2, true, Mode::kPerInputChannel, 0, 0.037079, 0.926975, 0.926975, 54.6241, 3.7079, 0.037079},
    {3, 1, false, Mode::kPerInputChannel, 9549.17, 0.647167, 3.12731, 5.8245, 0, 0, 0},
    {3, 2, false, Mode::kPerInputChannel, 5246.73, 0, 8.95306, 0, 0, 0, 1.14391},
    {1, 2, false, Mode::kPerInputChannel, 80.5629, 1.44755, 14.3881, 1.44755, 0, 0, 0.854129},
    {1, 1, false, Mode::kPerInputChannel, 318, 0.464276, 28.0312, 0.464276, 16.4079, 0, 0.891359},
    {5, 1, false, Mode::kPerInputChannel, 5957.35, 3.8487, 0, 96.2175, 25.5121, 0, 0},
    {5, 2, true, Mode::kInt32, 0, 0.037079, 0.926975, 0.926975, 54.6241, 3.7079, 0.037079},
    {3, 1, false, Mode::kInt32, 2222.84, 0.265715, 7.13918, 2.39144, 0, 0, 0.265715},
    {3, 2, false, Mode::kInt32, 2877, 0.275863, 2.31, 2.48277, 0, 0, 0.275863},
    {1, 2, false, Mode::kInt32, 3756.82, 0, 3.47162, 0, 3.28379, 0, 0.226874},
    {1, 1, false, Mode::kInt32, 1024.42, 0, 10.6678, 0, 8.43566, 0, 0.29889},
    {5, 1, false, Mode::kInt32, 1705.35, 0.251068, 17.5077, 6.27669, 0, 0, 0.251068},
};
t.pool_fixed = 196.466;
t.pool_per_out = 81.4529;
t.relu_fixed = 274.814;
t.relu_per_elem = 2.11708;
t.add_fixed = 120.801;
t.add_per_elem = 6.85;
t.linear_fixed = 370.767;
t.linear_per_mac = 9.38067;
t.linear_per_out = 0;
t.l3_setup = 342.246;
t.l3_per_byte = 0.155672;
