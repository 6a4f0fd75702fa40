# Sweeps and Monte Carlo (tools/sweep): many runs of one scenario in one process, on threads (and on
# MPI ranks, mpi_pool.cc): above the app layer, whose run status it reports for each run.
add_library(robosim_sweep SHARED sweep_spec.cc sweep_run.cc log_metrics.cc answer_sheet.cc heap_settings.cc sweep_table.cc thread_pool.cc progress.cc sweep_plots.cc)
target_link_libraries(robosim_sweep
  PUBLIC robosim_scenarios robosim_app Threads::Threads
  PRIVATE robosim_report robosim_render robosim_warnings)
# Across machines: Open MPI (Debian's libopenmpi-dev, installed by the setup script).
option(ROBOSIM_MPI "spread a sweep's runs over MPI ranks (mpirun, srun)" ON)
if(ROBOSIM_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(robosim_sweep PRIVATE mpi_pool.cc)
  target_link_libraries(robosim_sweep PRIVATE MPI::MPI_CXX)
else()
  target_sources(robosim_sweep PRIVATE mpi_pool_off.cc)
endif()
# The variant sheet's footer names the version.
target_compile_definitions(robosim_sweep PRIVATE ROBOSIM_VERSION="${PROJECT_VERSION}")
robosim_layer(robosim_sweep sweep)
robosim_library(robosim_sweep sweep sweep)
