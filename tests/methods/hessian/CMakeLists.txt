stenomap_test(test_hessian
  SOURCES test_kernels.cpp test_eigen_solver.cpp test_hessian_eigen.cpp test_itk_peer.cpp test_gl_hessian.cpp
  LIBS stenomap_hessian Eigen3::Eigen)
