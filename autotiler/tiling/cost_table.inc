// Cost-model constants, measured on gap8-emu. Regenerate with:
//   autotiler calibrate --plans 4 --rounds 2 --graph graphs/dronet.yaml (gap8-emu, 32 runs, 436 samples)
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "autotiler calibrate --plans 4 --rounds 2 --graph graphs/dronet.yaml (gap8-emu, 32 runs, 436 samples)";
t.dma_setup = 206.232;
t.dma_per_byte = 0.122768;
t.dma_per_line = 0.0759;
t.fork = 0;
t.step = 156.316;
t.conv = {
    {5, 2, true, Mode::kPerInputChannel, 0, 0.037079, 0.926975, 0.926975, 54.6241, 3.7079, 0.037079},
    {3, 1, false, Mode::kPerInputChannel, 9102.96, 0.65713, 0, 5.91417, 0, 0, 0},
    {3, 2, false, Mode::kPerInputChannel, 1772.63, 0.157881, 0, 1.42093, 0, 0, 1.07379},
    {1, 2, false, Mode::kPerInputChannel, 227.673, 1.68615, 13.7836, 1.68615, 0, 0, 0.433841},
    {1, 1, false, Mode::kPerInputChannel, 318, 0.464276, 28.0312, 0.464276, 16.4079, 0, 0.891359},
    {5, 1, false, Mode::kPerInputChannel, 3110.46, 3.58268, 86.2357, 89.5669, 12.1304, 0, 0},
    {5, 2, true, Mode::kInt32, 0, 0.037079, 0.926975, 0.926975, 54.6241, 3.7079, 0.037079},
    {3, 1, false, Mode::kInt32, 6090.75, 0.0666727, 3.11248, 0.600054, 0, 0, 0.57979},
    {3, 2, false, Mode::kInt32, 4230.91, 0, 0.64964, 0, 0, 0, 0.833797},
    {1, 2, false, Mode::kInt32, 3971.71, 0, 3.15847, 0, 6.34776, 0, 0.084943},
    {1, 1, false, Mode::kInt32, 0, 0, 14.3068, 0, 13.1782, 0, 0.123578},
    {5, 1, false, Mode::kInt32, 4837.84, 0, 0, 0, 0, 0, 0.81342},
};
t.pool_fixed = 196.466;
t.pool_per_out = 81.4529;
t.relu_fixed = 130.141;
t.relu_per_elem = 1.78065;
t.add_fixed = 120.801;
t.add_per_elem = 6.85;
t.linear_fixed = 370.767;
t.linear_per_mac = 9.38067;
t.linear_per_out = 0;
t.l3_setup = 342.246;
t.l3_per_byte = 0.155672;
