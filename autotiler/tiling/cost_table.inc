// Cost-model constants, measured on gap8-emu. Regenerate with:
//   autotiler calibrate --plans 4 --graph graphs/dronet.yaml (gap8-emu, 24 runs, 320 samples)
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "autotiler calibrate --plans 4 --graph graphs/dronet.yaml (gap8-emu, 24 runs, 320 samples)";
t.dma_setup = 174.236;
t.dma_per_byte = 0.122768;
t.dma_per_line = 0.0759;
t.fork = 0;
t.step = 233.046;
t.conv = {
    {5, 2, true, Mode::kPerInputChannel, 0, 0, 0, 0, 35.8394, 0, 1.36113},
    {3, 1, false, Mode::kPerInputChannel, 9147.11, 0.687881, 4.86739, 6.19093, 0, 0, 0.0999786},
    {3, 2, false, Mode::kPerInputChannel, 11297.2, 0.256185, 7.01502, 2.30567, 0, 0, 0.860181},
    {1, 2, false, Mode::kPerInputChannel, 0, 0.385923, 30.1181, 0.385923, 27.4309, 0, 0.385923},
    {1, 1, false, Mode::kPerInputChannel, 1599, 1.21014, 22.9444, 1.21014, 20.3533, 0, 0.538534},
    {5, 1, false, Mode::kPerInputChannel, 6699.08, 3.65338, 73.2496, 91.3344, 0.97171, 0, 0},
    {5, 2, true, Mode::kInt32, 0, 0, 0, 0, 35.817, 0, 1.36106},
    {3, 1, false, Mode::kInt32, 4958.87, 0.171853, 0, 1.54668, 0, 0, 0.534331},
    {3, 2, false, Mode::kInt32, 2628.33, 0, 0, 0, 0, 0, 1.02848},
    {1, 2, false, Mode::kInt32, 988.454, 0.117946, 15.4263, 0.117946, 0, 0, 0.117946},
    {1, 1, false, Mode::kInt32, 1730.52, 0, 0, 0, 2.48272, 0, 1.31742},
    {5, 1, false, Mode::kInt32, 3163.56, 0.252038, 0, 6.30095, 10.7195, 0, 0.252038},
};
t.pool_fixed = 162.559;
t.pool_per_out = 82.2835;
t.relu_fixed = 327.43;
t.relu_per_elem = 11.9153;
t.add_fixed = 289.127;
t.add_per_elem = 18.8996;
t.linear_fixed = 325.54;
t.linear_per_mac = 9.80866;
t.linear_per_out = 0;
t.l3_setup = 343.219;
t.l3_per_byte = 0.155663;
