/* glu_quadrics: the four GLU quadrics, each with another draw style and
   normal mode - a smooth-shaded lit sphere (GLU_FILL, GLU_SMOOTH), a
   flat-shaded lit cylinder (GLU_FILL, GLU_FLAT) open at both ends, a wire
   disk with a hole (GLU_LINE), a partial disk drawn as points (GLU_POINT),
   a silhouette partial disk (GLU_SILHOUETTE) and an inside-out sphere
   (GLU_INSIDE orientation) lit from inside. Drawn directly, no display lists. */
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLUquadricObj *q;
static GLfloat spin = 0.0f;

static void GLAPIENTRY quadricError(GLenum code)
{
    fprintf(stderr, "quadric error: %s\n", (const char *)gluErrorString(code));
    exit(1);
}

static void init(void)
{
    GLfloat ambient[] = {0.5f, 0.5f, 0.5f, 1.0f};
    GLfloat specular[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat position[] = {1.0f, 1.0f, 1.0f, 0.0f};
    GLfloat model_ambient[] = {0.5f, 0.5f, 0.5f, 1.0f};

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);

    q = gluNewQuadric();
    gluQuadricCallback(q, GLU_ERROR, (void (GLAPIENTRY *)(void))quadricError);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* smooth lit sphere */
    glEnable(GL_LIGHTING);
    glShadeModel(GL_SMOOTH);
    gluQuadricDrawStyle(q, GLU_FILL);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluQuadricOrientation(q, GLU_OUTSIDE);
    glPushMatrix();
    glTranslatef(-1.0f, -1.0f, 0.0f);
    gluSphere(q, 0.75, 15, 10);
    glPopMatrix();

    /* flat lit cylinder, tapered */
    glShadeModel(GL_FLAT);
    gluQuadricNormals(q, GLU_FLAT);
    glPushMatrix();
    glTranslatef(-1.0f, 1.0f, 0.0f);
    glRotatef(300.0f + spin, 1.0f, 0.0f, 0.0f);
    gluCylinder(q, 0.5, 0.3, 1.0, 15, 5);
    glPopMatrix();

    /* inside-out sphere: its normals point inwards, so the near side we see
       faces away from the light and shows only the ambient terms */
    glShadeModel(GL_SMOOTH);
    gluQuadricNormals(q, GLU_SMOOTH);
    gluQuadricOrientation(q, GLU_INSIDE);
    glPushMatrix();
    glScalef(0.4f, 0.4f, 0.4f);
    gluSphere(q, 1.0, 12, 8);
    glPopMatrix();
    gluQuadricOrientation(q, GLU_OUTSIDE);

    /* wire disk with a hole, unlit */
    glDisable(GL_LIGHTING);
    glColor3f(0.0f, 1.0f, 1.0f);
    gluQuadricDrawStyle(q, GLU_LINE);
    gluQuadricNormals(q, GLU_NONE);
    glPushMatrix();
    glTranslatef(1.0f, 1.0f, 0.0f);
    glRotatef(spin, 0.0f, 0.0f, 1.0f);
    gluDisk(q, 0.25, 1.0, 20, 4);
    glPopMatrix();

    /* partial disk as points */
    glColor3f(1.0f, 1.0f, 0.0f);
    gluQuadricDrawStyle(q, GLU_POINT);
    glPushMatrix();
    glTranslatef(1.0f, -1.0f, 0.0f);
    gluPartialDisk(q, 0.0, 1.0, 20, 4, 0.0, 225.0);
    glPopMatrix();

    /* silhouette of a partial annulus */
    glColor3f(1.0f, 0.4f, 0.4f);
    gluQuadricDrawStyle(q, GLU_SILHOUETTE);
    glPushMatrix();
    glTranslatef(1.0f, -1.0f, 0.0f);
    gluPartialDisk(q, 0.5, 0.9, 20, 4, 240.0, 100.0 + spin);
    glPopMatrix();

    glutSwapBuffers();
}

static void idle(void)
{
    spin += 7.5f;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-2.5, 2.5, -2.5 * (GLfloat)h / (GLfloat)w, 2.5 * (GLfloat)h / (GLfloat)w, -10.0, 10.0);
    else
        glOrtho(-2.5 * (GLfloat)w / (GLfloat)h, 2.5 * (GLfloat)w / (GLfloat)h, -2.5, 2.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(360, 360);
    glutCreateWindow("glu_quadrics");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    gluDeleteQuadric(q);
    return 0;
}
