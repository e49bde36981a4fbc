/* spec_deviation: a lit sphere whose specular term hits a documented Mesa
   deviation from the GL spec (README "Modes": shininess 0 with a spot light;
   Mesa weights the specular term by (n.l)^(n.l), the spec by 1). fixedgl's
   default mode draws it as Mesa does, --mode spec differently: the known,
   honest difference fixedgl-compare's tests must detect. */
#include <GL/glut.h>

static void display(void)
{
    GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat grey[] = {0.3f, 0.3f, 0.3f, 1.0f};
    GLfloat none[] = {0.0f};
    GLfloat position[] = {0.0f, 0.0f, 3.0f, 1.0f};
    GLfloat direction[] = {0.0f, 0.0f, -1.0f};
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightfv(GL_LIGHT0, GL_SPOT_DIRECTION, direction);
    glLightf(GL_LIGHT0, GL_SPOT_CUTOFF, 45.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glMaterialfv(GL_FRONT, GL_SPECULAR, white);
    glMaterialfv(GL_FRONT, GL_SHININESS, none);
    glutSolidSphere(1.0, 24, 16);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(160, 120);
    glutCreateWindow("spec_deviation");
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
