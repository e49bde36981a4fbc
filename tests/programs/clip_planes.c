/* clip_planes: two user clip planes cut away the lower half (y < 0) and the
   left half (x < 0) of a sphere, leaving a quarter. A lit solid sphere sits
   inside a wire one; the planes are given in eye coordinates of a rotated
   frame, and the model turns a little each frame. */
#include <GL/glut.h>
#include <GL/glu.h>

static GLfloat angle = 0.0f;

static void display(void)
{
    GLdouble keep_upper[4] = {0.0, 1.0, 0.0, 0.0}; /* y >= 0 */
    GLdouble keep_right[4] = {1.0, 0.0, 0.0, 0.0}; /* x >= 0 */
    GLdouble slab[4] = {0.0, 0.0, -1.0, 0.6};     /* z <= 0.6 */

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(angle, 0.0f, 1.0f, 0.0f);

    /* the planes are transformed by the modelview matrix current when
       glClipPlane is called, so they turn with the model */
    glClipPlane(GL_CLIP_PLANE0, keep_upper);
    glEnable(GL_CLIP_PLANE0);
    glClipPlane(GL_CLIP_PLANE1, keep_right);
    glEnable(GL_CLIP_PLANE1);

    glRotatef(90.0f, 1.0f, 0.0f, 0.0f);
    glDisable(GL_LIGHTING);
    glColor3f(1.0f, 1.0f, 1.0f);
    glutWireSphere(1.0, 20, 16);

    glEnable(GL_LIGHTING);
    glClipPlane(GL_CLIP_PLANE2, slab);
    glEnable(GL_CLIP_PLANE2);
    glutSolidSphere(0.8, 24, 18);
    glDisable(GL_CLIP_PLANE2);

    glDisable(GL_CLIP_PLANE0);
    glDisable(GL_CLIP_PLANE1);
    glPopMatrix();

    /* an unclipped torus for comparison */
    glPushMatrix();
    glTranslatef(-1.2f, -1.0f, 0.0f);
    glutSolidTorus(0.1, 0.3, 10, 20);
    glPopMatrix();
    glutSwapBuffers();
}

static void idle(void)
{
    angle += 15.0f;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(60.0, (GLfloat)w / (GLfloat)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.0f);
}

int main(int argc, char **argv)
{
    GLfloat position[] = {1.0f, 2.0f, 3.0f, 0.0f};
    GLfloat diffuse[] = {0.9f, 0.4f, 0.2f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(320, 320);
    glutCreateWindow("clip_planes");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_SMOOTH);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE); /* the cut shows the inside */
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
