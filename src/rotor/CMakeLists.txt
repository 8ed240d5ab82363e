# Module 'rotor' (rotorsim_rotor): the elastic main rotor of paper Appendix A: blade kinematics, element
# loads through Leishman-Beddoes, modal response, inflow and fuselage-flow coupling, hub loads.
