// Cost-model constants, measured on gap8-emu. Regenerate with:
//   autotiler calibrate --plans 4 --rounds 3 --graph graphs/dronet.yaml (gap8-emu, 36 runs, 714 samples)
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "autotiler calibrate --plans 4 --rounds 3 --graph graphs/dronet.yaml (gap8-emu, 36 runs, 714 samples)";
t.dma_setup = 141.928;
t.dma_per_byte = 0.122768;
t.dma_per_line = 0.0759;
t.fork = 0;
t.step = 163.662;
t.conv = {
    {5, 2, 4, Mode::kPerInputChannel, 0, 0.0346413, 0.866035, 0.866035, 55.784, 3.46414, 0.0346413},
    {3, 1, 2, Mode::kPerInputChannel, 3723.38, 0.529229, 8.90088, 4.76306, 3.59649, 0, 0},
    {3, 2, 2, Mode::kPerInputChannel, 1986.67, 0.516993, 8.17204, 4.65294, 3.05972, 207.264, 0.0337583},
    {1, 2, 3, Mode::kPerInputChannel, 0, 1.20143, 17.3415, 1.20143, 0, 0, 1.26087},
    {1, 1, 3, Mode::kPerInputChannel, 318, 0.463523, 28.0312, 0.463523, 16.4561, 0, 0.890606},
    {5, 1, 2, Mode::kPerInputChannel, 2186.83, 3.75639, 71.8494, 93.9098, 18.9639, 31.2021, 0},
    {5, 2, 1, Mode::kPerInputChannel, 0, 0, 0, 0, 73.6114, 0, 0},
    {3, 2, 1, Mode::kPerInputChannel, 0, 0.173406, 1.56066, 1.56066, 43.426, 21.1378, 0.173406},
    {1, 1, 1, Mode::kPerInputChannel, 1201.33, 0.471148, 0.471147, 0.471147, 98.1011, 0, 0.235574},
    {1, 2, 1, Mode::kPerInputChannel, 1673.28, 0.0868596, 0.0868596, 0.0868596, 28.6579, 0, 0.0868596},
    {5, 2, 2, Mode::kPerInputChannel, 2223.57, 0.597455, 37.3418, 14.9364, 3.39218, 0, 0.0169609},
    {5, 2, 4, Mode::kInt32, 0, 0.0346413, 0.866035, 0.866035, 55.784, 3.46414, 0.0346413},
    {3, 1, 1, Mode::kInt32, 0, 0.226855, 48.5931, 2.04169, 14.099, 0, 0.0268136},
    {3, 2, 1, Mode::kInt32, 1411.04, 0, 16.6347, 0, 9.01522, 17.2683, 0.469906},
    {1, 2, 1, Mode::kInt32, 541.681, 0, 9.31942, 0, 8.25742, 0, 0.0380381},
    {1, 1, 1, Mode::kInt32, 0, 0, 37.8591, 0, 2.91206, 0, 0},
    {5, 1, 1, Mode::kInt32, 0, 0, 47.8443, 0, 20.5317, 0, 0.542742},
    {5, 2, 1, Mode::kInt32, 0, 0.127996, 15.4113, 3.1999, 20.2018, 0, 0.190607},
};
t.pool_fixed = 209.748;
t.pool_per_out = 80.6742;
t.relu_fixed = 243.093;
t.relu_per_elem = 1.59501;
t.add_fixed = 229.92;
t.add_per_elem = 6.36875;
t.linear_fixed = 339.683;
t.linear_per_mac = 9.51508;
t.linear_per_out = 0;
t.l3_setup = 358.716;
t.l3_per_byte = 0.155565;
