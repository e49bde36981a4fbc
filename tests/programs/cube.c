/* cube: a wire cube stretched along y by a modelling scale, seen through a
   perspective frustum from an eye placed with gluLookAt (single-buffered). */
#include <GL/glut.h>
#include <GL/glu.h>

static void init(void)
{
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_FLAT);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glLoadIdentity();
    /* viewing transformation: eye at z = 5 looking at the origin */
    gluLookAt(0.0, 0.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    /* modelling transformation: twice as tall as it is wide */
    glScalef(1.0f, 2.0f, 1.0f);
    glutWireCube(1.0);
    /* a smaller, tilted solid cube inside, so faces are drawn as well as edges */
    glPushMatrix();
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glColor3f(0.2f, 0.5f, 0.9f);
    glutSolidCube(0.4);
    glPopMatrix();
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 1.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(320, 320);
    glutInitWindowPosition(100, 100);
    glutCreateWindow("cube");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
