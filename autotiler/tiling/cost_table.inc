// Cost-model constants. Initial values from GAP8.md's measured figures (DMA 7.9 B/cycle,
// 256 B in 105 cycles, fork + barrier about 30 cycles) and the kernels' instruction counts;
// replace by running `autotiler calibrate` (see docs/autotiler.md).
// Included by cost_model.cc inside a function that fills CostTable t.
t.source = "initial estimates from GAP8.md (not calibrated)";
t.dma_setup = 40;
t.dma_per_byte = 0.127;
t.dma_per_line = 8;
t.fork = 60;
t.step = 40;
t.conv = {
    {1, Mode::kPerInputChannel, 80, 1.6, 6, 6},
    {3, Mode::kPerInputChannel, 80, 1.6, 6, 6},
    {5, Mode::kPerInputChannel, 80, 1.6, 6, 6},
    {1, Mode::kInt32, 80, 1.2, 6, 2},
    {3, Mode::kInt32, 80, 1.2, 6, 2},
    {5, Mode::kInt32, 80, 1.2, 6, 2},
};
t.pool_fixed = 60;
t.pool_per_out = 8;
t.relu_fixed = 40;
t.relu_per_elem = 2;
t.add_fixed = 40;
t.add_per_elem = 3;
t.linear_fixed = 80;
t.linear_per_mac = 2;
t.linear_per_out = 20;
t.l3_setup = 80;
t.l3_per_byte = 1;
