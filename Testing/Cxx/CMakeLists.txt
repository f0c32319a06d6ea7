# Cxx tests
