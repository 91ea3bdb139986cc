/// \file
/// `shockchain-lmp`: Debian's LAMMPS (liblammps) with the pair style `shockchain` and the fix
/// `shockchain/wall` registered. It takes
/// the command line of `lmp` (-in, -var, -log, -screen, -echo, -partition, ...) and runs under mpirun.
/// The styles are added to the library's factories (Force::pair_map and Modify::fix_map, public) before
/// the input is read, so no LAMMPS rebuild is needed; `read_restart` finds them there too.

#include "fix_shockchain_wall.hpp"
#include "pair_shockchain.hpp"

#include "force.h"
#include "input.h"
#include "lammps.h"
#include "modify.h"

#include <mpi.h>

int main(int argc, char** argv)
{
    MPI_Init(&argc, &argv);
    auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
    (*lmp->force->pair_map)["shockchain"] = &LAMMPS_NS::PairShockchain::creator;
    (*lmp->modify->fix_map)["shockchain/wall"] = &LAMMPS_NS::FixShockchainWall::creator;
    lmp->input->file();
    delete lmp;
    MPI_Barrier(MPI_COMM_WORLD);
    MPI_Finalize();
    return 0;
}
