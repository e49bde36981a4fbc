/* teapot_materials: a 3 x 3 grid of teapots, each with a metal- or stone-like
   material (ambient, diffuse, specular, shininess); a local viewer, and the
   teapot's clockwise front faces honoured for back-face culling. The whole
   grid turns slowly about y, driven by the idle callback. */
#include <GL/glut.h>
#include <GL/glu.h>

struct material {
    GLfloat ambient[4], diffuse[4], specular[4];
    GLfloat shininess;
};

/* hand-picked approximations of familiar surfaces */
static const struct material materials[9] = {
    {{0.30f, 0.22f, 0.05f, 1}, {0.78f, 0.57f, 0.11f, 1}, {0.99f, 0.94f, 0.80f, 1}, 28.0f},  /* brassy */
    {{0.20f, 0.12f, 0.05f, 1}, {0.70f, 0.43f, 0.18f, 1}, {0.40f, 0.27f, 0.17f, 1}, 25.0f},  /* bronzy */
    {{0.25f, 0.25f, 0.25f, 1}, {0.40f, 0.40f, 0.40f, 1}, {0.77f, 0.77f, 0.77f, 1}, 77.0f},  /* chromish */
    {{0.02f, 0.17f, 0.02f, 1}, {0.08f, 0.61f, 0.08f, 1}, {0.63f, 0.73f, 0.63f, 1}, 76.0f},  /* green stone */
    {{0.13f, 0.22f, 0.16f, 1}, {0.54f, 0.89f, 0.63f, 1}, {0.32f, 0.32f, 0.32f, 1}, 12.0f},  /* pale stone */
    {{0.17f, 0.01f, 0.01f, 1}, {0.61f, 0.04f, 0.04f, 1}, {0.73f, 0.63f, 0.63f, 1}, 77.0f},  /* red gem */
    {{0.25f, 0.21f, 0.21f, 1}, {1.00f, 0.83f, 0.83f, 1}, {0.30f, 0.30f, 0.30f, 1}, 11.0f},  /* pearly */
    {{0.00f, 0.05f, 0.06f, 1}, {0.00f, 0.50f, 0.50f, 1}, {0.50f, 0.50f, 0.50f, 1}, 32.0f},  /* cyan plastic */
    {{0.05f, 0.05f, 0.00f, 1}, {0.50f, 0.50f, 0.00f, 1}, {0.60f, 0.60f, 0.50f, 1}, 32.0f},  /* yellow plastic */
};

static GLfloat spin = 0.0f;

static void init(void)
{
    GLfloat ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat position[] = {0.0f, 3.0f, 3.0f, 0.0f};
    GLfloat model_ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};

    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, specular);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glLightModeli(GL_LIGHT_MODEL_LOCAL_VIEWER, GL_TRUE);

    glFrontFace(GL_CW); /* the GLUT teapot's front faces wind clockwise */
    glCullFace(GL_BACK);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.12f, 1.0f);
}

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    for (i = 0; i < 9; ++i) {
        const struct material *m = &materials[i];
        glPushMatrix();
        glTranslatef(-3.0f + 3.0f * (GLfloat)(i % 3), 3.0f - 3.0f * (GLfloat)(i / 3), 0.0f);
        glRotatef(spin + 20.0f * (GLfloat)i, 0.0f, 1.0f, 0.0f);
        glMaterialfv(GL_FRONT, GL_AMBIENT, m->ambient);
        glMaterialfv(GL_FRONT, GL_DIFFUSE, m->diffuse);
        glMaterialfv(GL_FRONT, GL_SPECULAR, m->specular);
        glMaterialf(GL_FRONT, GL_SHININESS, m->shininess);
        glutSolidTeapot(1.0);
        glPopMatrix();
    }
    glutSwapBuffers();
}

static void idle(void)
{
    spin += 10.0f;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 1.0, 40.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -12.0f);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(360, 360);
    glutCreateWindow("teapot_materials");
    init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
