#include "Plain.h"

namespace RAPTOR {

Plain::Plain(int Nact) : Trajectories(Nact, VecX::Zero(1), Nact) {}

void Plain::evaluate(const VecX& z, double, VecX& q_out, VecX& q_d_out, VecX& q_dd_out, MatX* pq,
                     MatX*, MatX*, MatX*, MatX*, MatX*) const {
    q_out = z;
    q_d_out.setZero();
    q_dd_out.setZero();
    if (pq != nullptr) {
        pq->setIdentity();
    }
}

}  // namespace RAPTOR
