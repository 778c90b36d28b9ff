// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin listing cost: reading the metadata of 20 plugins without loading them, and scanning
// plus registering (the libraries are mapped after the first iteration, so this is the
// registration cost; bench_plugins.sh measures first loads in fresh processes).
#include "pxFilterRegistry.h"
#include "pxPluginManager.h"
#include "pxReaderRegistry.h"

#include <benchmark/benchmark.h>

namespace
{
void BM_ScanMetadata20(benchmark::State& state)
{
  for (auto _ : state)
  {
    parallax::ReaderRegistry readers;
    parallax::FilterRegistry filters;
    parallax::PluginManager manager(readers, filters);
    manager.addSearchPath(PARALLAX_BENCH_PLUGIN_DIR);
    manager.scan();
    benchmark::DoNotOptimize(manager.plugins().size());
  }
}
BENCHMARK(BM_ScanMetadata20)->Unit(benchmark::kMillisecond);

void BM_ScanAndRegister20(benchmark::State& state)
{
  for (auto _ : state)
  {
    parallax::ReaderRegistry readers;
    parallax::FilterRegistry filters;
    parallax::PluginManager manager(readers, filters);
    manager.addSearchPath(PARALLAX_BENCH_PLUGIN_DIR);
    manager.scan();
    benchmark::DoNotOptimize(manager.loadAll());
  }
}
BENCHMARK(BM_ScanAndRegister20)->Unit(benchmark::kMillisecond);
} // namespace

BENCHMARK_MAIN();
