** Unit cube, one C3D8, symmetry planes x=0, y=0, z=0; the top face z=1 is moved in z.
*NODE
1, 0., 0., 0.
2, 1., 0., 0.
3, 1., 1., 0.
4, 0., 1., 0.
5, 0., 0., 1.
6, 1., 0., 1.
7, 1., 1., 1.
8, 0., 1., 1.
*ELEMENT, TYPE=C3D8, ELSET=CUBE
1, 1, 2, 3, 4, 5, 6, 7, 8
*NSET, NSET=XSYM
1, 4, 5, 8
*NSET, NSET=YSYM
1, 2, 5, 6
*NSET, NSET=ZSYM
1, 2, 3, 4
*NSET, NSET=TOP
5, 6, 7, 8
*NSET, NSET=CORNER
7
*SOLID SECTION, ELSET=CUBE, MATERIAL=MAT
