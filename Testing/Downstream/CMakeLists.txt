# Downstream tests
