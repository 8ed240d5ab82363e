# Module 'analysis' (rotorsim_analysis): analyses built on the rotor (and later the aircraft): the isolated
# rotor in a wind tunnel, its march to a periodic state and its trim (SUNDIALS KINSOL).
target_link_libraries(rotorsim_analysis PRIVATE SUNDIALS::kinsol SUNDIALS::nvecserial SUNDIALS::sunmatrixdense
                                                SUNDIALS::sunlinsoldense)
