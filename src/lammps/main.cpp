/// \file
/// `shockchain-lmp`: Debian's LAMMPS (liblammps) with the pair style `shockchain` registered. It takes
/// the command line of `lmp` (-in, -var, -log, -screen, -echo, -partition, ...) and runs under mpirun.
/// The style is added to the library's pair-style factory (Force::pair_map, public) before the input
/// is read, so no LAMMPS rebuild is needed; `read_restart` finds it there too.

#include "pair_shockchain.hpp"

#include "force.h"
#include "input.h"
#include "lammps.h"

#include <mpi.h>

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    (*lmp->force->pair_map)["shockchain"] = &LAMMPS_NS::PairShockchain::creator;
    lmp->input->file();
    delete lmp;
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Finalize();
    return 0;
}
