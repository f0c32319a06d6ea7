# ParaView tests
