// Cost-model constants, measured on gap8-emu. Regenerate with:
//   autotiler calibrate --plans 4 --rounds 3 --graph graphs/dronet.yaml (gap8-emu, 36 runs, 582 samples)
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "autotiler calibrate --plans 4 --rounds 3 --graph graphs/dronet.yaml (gap8-emu, 36 runs, 582 samples)";
t.dma_setup = 167.928;
t.dma_per_byte = 0.122768;
t.dma_per_line = 0.0759;
t.fork = 0;
t.step = 239.42;
t.conv = {
    {5, 2, 4, Mode::kPerInputChannel, 0, 0.0346413, 0.866035, 0.866035, 55.784, 3.46414, 0.0346413},
    {3, 1, 2, Mode::kPerInputChannel, 3777.68, 0.544737, 8.20544, 4.90263, 2.89191, 0, 0},
    {3, 2, 2, Mode::kPerInputChannel, 1938.08, 0.385452, 7.62746, 3.46907, 0, 0, 0.385452},
    {1, 2, 3, Mode::kPerInputChannel, 0, 1.65594, 22.0495, 1.65594, 0, 0, 0.337576},
    {1, 1, 3, Mode::kPerInputChannel, 318, 0.463523, 28.0312, 0.463523, 16.4561, 0, 0.890606},
    {5, 1, 2, Mode::kPerInputChannel, 1890.9, 3.612, 88.5192, 90.3001, 8.28266, 0, 0},
    {5, 2, 1, Mode::kPerInputChannel, 0, 0, 0, 0, 73.6114, 0, 0},
    {3, 2, 1, Mode::kPerInputChannel, 304.774, 0.54201, 4.87809, 4.87809, 16.1225, 0, 0.54201},
    {5, 2, 4, Mode::kInt32, 0, 0.0346413, 0.866035, 0.866035, 55.784, 3.46414, 0.0346413},
    {3, 1, 1, Mode::kInt32, 0, 0.367852, 18.7717, 3.31067, 5.1232, 0, 0.036797},
    {3, 2, 1, Mode::kInt32, 1181.46, 0, 15.8761, 0, 3.40102, 0, 0.608487},
    {1, 2, 1, Mode::kInt32, 713, 0, 5.20869, 0, 9.35638, 0, 0.120284},
    {1, 1, 1, Mode::kInt32, 0, 0, 13.3073, 0, 13.4947, 0, 0.147999},
    {5, 1, 1, Mode::kInt32, 0, 0, 26.6296, 0, 36.5047, 0, 0.49675},
    {5, 2, 1, Mode::kInt32, 0, 0, 0, 0, 19.0144, 0, 1.17094},
};
t.pool_fixed = 209.748;
t.pool_per_out = 80.6742;
t.relu_fixed = 204.966;
t.relu_per_elem = 1.6745;
t.add_fixed = 241.823;
t.add_per_elem = 6.31133;
t.linear_fixed = 339.683;
t.linear_per_mac = 9.51508;
t.linear_per_out = 0;
t.l3_setup = 351.875;
t.l3_per_byte = 0.155614;
