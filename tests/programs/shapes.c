/* shapes: every GLUT solid in the top rows and its wire version below, lit,
   turning a little each frame. */
#include <GL/freeglut.h> /* freeglut-only shapes: cylinder, rhombic dodecahedron, sponge */
#include <GL/glu.h>

static float angle = 20.0f;

static void place(int col, int row)
{
    glTranslatef(-4.5f + 1.5f * (float)col, 2.25f - 1.5f * (float)row, 0.0f);
    glRotatef(angle, 1.0f, 1.0f, 0.0f);
}

static void display(void)
{
    int solid;
    double offset[3] = {0.0, 0.0, 0.0};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (solid = 1; solid >= 0; --solid) {
        int row0 = solid ? 0 : 2;
        GLfloat colour[4] = {0.8f, 0.5f, 0.2f, 1.0f};
        if (!solid) { colour[0] = 0.3f; colour[1] = 0.7f; colour[2] = 0.9f; }
        glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, colour);
        glPushMatrix(); place(0, row0); if (solid) glutSolidCube(0.9); else glutWireCube(0.9); glPopMatrix();
        glPushMatrix(); place(1, row0); if (solid) glutSolidSphere(0.55, 16, 12); else glutWireSphere(0.55, 12, 8); glPopMatrix();
        glPushMatrix(); place(2, row0); if (solid) glutSolidCone(0.5, 1.0, 16, 4); else glutWireCone(0.5, 1.0, 12, 3); glPopMatrix();
        glPushMatrix(); place(3, row0); if (solid) glutSolidTorus(0.15, 0.45, 10, 20); else glutWireTorus(0.15, 0.45, 8, 16); glPopMatrix();
        glPushMatrix(); place(4, row0); if (solid) glutSolidCylinder(0.4, 0.9, 16, 3); else glutWireCylinder(0.4, 0.9, 12, 3); glPopMatrix();
        glPushMatrix(); place(5, row0); glFrontFace(GL_CW); if (solid) glutSolidTeapot(0.45); else glutWireTeapot(0.45); glFrontFace(GL_CCW); glPopMatrix();
        glPushMatrix(); place(6, row0); glScalef(0.6f, 0.6f, 0.6f); if (solid) glutSolidTetrahedron(); else glutWireTetrahedron(); glPopMatrix();
        glPushMatrix(); place(0, row0 + 1); glScalef(0.6f, 0.6f, 0.6f); if (solid) glutSolidOctahedron(); else glutWireOctahedron(); glPopMatrix();
        glPushMatrix(); place(1, row0 + 1); glScalef(0.35f, 0.35f, 0.35f); if (solid) glutSolidDodecahedron(); else glutWireDodecahedron(); glPopMatrix();
        glPushMatrix(); place(2, row0 + 1); glScalef(0.6f, 0.6f, 0.6f); if (solid) glutSolidIcosahedron(); else glutWireIcosahedron(); glPopMatrix();
        glPushMatrix(); place(3, row0 + 1); glScalef(0.6f, 0.6f, 0.6f); if (solid) glutSolidRhombicDodecahedron(); else glutWireRhombicDodecahedron(); glPopMatrix();
        glPushMatrix(); place(4, row0 + 1); glScalef(0.6f, 0.6f, 0.6f); if (solid) glutSolidSierpinskiSponge(2, offset, 1.0); else glutWireSierpinskiSponge(2, offset, 1.0); glPopMatrix();
    }
    glutSwapBuffers();
}

static void idle(void)
{
    angle += 5.0f;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-5.5, 5.5, -5.5 * h / w, 5.5 * h / w, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    GLfloat position[] = {2.0f, 3.0f, 4.0f, 0.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(480, 360);
    glutCreateWindow("shapes");
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
