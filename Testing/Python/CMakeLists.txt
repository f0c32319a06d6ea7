# Python tests
