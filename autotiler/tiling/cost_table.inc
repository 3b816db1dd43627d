// Cost-model constants, measured on gap8-emu. Regenerate with:
//   autotiler calibrate --plans 4 --rounds 3 --graph graphs/dronet.yaml (gap8-emu, 36 runs, 714 samples)
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "autotiler calibrate --plans 4 --rounds 3 --graph graphs/dronet.yaml (gap8-emu, 36 runs, 714 samples)";
t.dma_setup = 140.863;
t.dma_per_byte = 0.122768;
t.dma_per_line = 0.0759;
t.fork = 0;
t.step = 161.226;
t.conv = {
    {5, 2, 4, Mode::kPerInputChannel, 0, 0.0346413, 0.866035, 0.866035, 55.784, 3.46414, 0.0346413},
    {3, 1, 2, Mode::kPerInputChannel, 3723.38, 0.529229, 8.90088, 4.76306, 3.59649, 0, 0},
    {3, 2, 2, Mode::kPerInputChannel, 2142.96, 0.542704, 6.91484, 4.88434, 1.69288, 211.762, 0.0473889},
    {1, 2, 3, Mode::kPerInputChannel, 45.8994, 1.6939, 15.2989, 1.6939, 0, 0, 0.395125},
    {1, 1, 3, Mode::kPerInputChannel, 318, 0.463523, 28.0312, 0.463523, 16.4561, 0, 0.890606},
    {5, 1, 2, Mode::kPerInputChannel, 4315.75, 3.74114, 80.9329, 93.5286, 0, 21.658, 0},
    {5, 2, 1, Mode::kPerInputChannel, 0, 0, 0, 0, 73.6114, 0, 0},
    {3, 2, 1, Mode::kPerInputChannel, 588.983, 0.0225122, 0.20261, 0.20261, 54.3787, 23.6572, 0.0225121},
    {1, 1, 1, Mode::kPerInputChannel, 1199.05, 0.484473, 0.484473, 0.484473, 97.9986, 0, 0.242237},
    {1, 2, 1, Mode::kPerInputChannel, 1674.58, 0.0970296, 0.0970295, 0.0970295, 28.5825, 0, 0.0970295},
    {5, 2, 2, Mode::kPerInputChannel, 93.5929, 0.540198, 48.5928, 13.5049, 0, 0, 0.0718264},
    {5, 2, 4, Mode::kInt32, 0, 0.0346413, 0.866035, 0.866035, 55.784, 3.46414, 0.0346413},
    {3, 1, 1, Mode::kInt32, 0, 0.257607, 56.4586, 2.31846, 6.61822, 0, 0.038425},
    {3, 2, 1, Mode::kInt32, 716.402, 0, 16.7779, 0, 11.0186, 16.4864, 0.457984},
    {1, 2, 1, Mode::kInt32, 898.087, 0, 7.87629, 0, 8.97972, 0, 0.0481168},
    {1, 1, 1, Mode::kInt32, 0, 0, 44.3801, 0, 3.86964, 0, 0},
    {5, 1, 1, Mode::kInt32, 0, 0, 53.7398, 0, 0, 0, 0.760126},
    {5, 2, 1, Mode::kInt32, 0, 0.0989751, 14.6789, 2.47438, 22.451, 0, 0.229558},
};
t.pool_fixed = 209.748;
t.pool_per_out = 80.6742;
t.relu_fixed = 198.707;
t.relu_per_elem = 1.69582;
t.add_fixed = 234.539;
t.add_per_elem = 6.33452;
t.linear_fixed = 339.683;
t.linear_per_mac = 9.51508;
t.linear_per_out = 0;
t.l3_setup = 358.716;
t.l3_per_byte = 0.155565;
